#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace torsion::core {

const char *quantityGuessName(QuantityGuess guess) noexcept
{
    switch (guess) {
    case QuantityGuess::Unknown:
        return "unknown";
    case QuantityGuess::Time:
        return "time";
    case QuantityGuess::AngularDisplacement:
        return "angular_displacement";
    case QuantityGuess::AngularSpeed:
        return "angular_speed";
    case QuantityGuess::PulseEdgeTimes:
        return "pulse_edge_times";
    case QuantityGuess::PulseCounterTicks:
        return "pulse_counter_ticks";
    case QuantityGuess::TachoSquareWave:
        return "tacho_square_wave";
    }
    return "unknown";
}

QuantityGuess guessFromUnit(const std::string &unit)
{
    const std::optional<UnitInfo> u = findUnit(unit);
    if (!u)
        return QuantityGuess::Unknown;
    switch (u->dimension) {
    case Dimension::Angle:
        return QuantityGuess::AngularDisplacement;
    case Dimension::AngularSpeed:
        return QuantityGuess::AngularSpeed;
    case Dimension::Ticks:
        return QuantityGuess::PulseCounterTicks;
    default:
        return QuantityGuess::Unknown;
    }
}

const SourceChannel *ChannelCatalogue::find(const std::string &idOrName) const
{
    for (const SourceChannel &c : channels)
        if (c.id == idOrName)
            return &c;
    const SourceChannel *byName = nullptr;
    for (const SourceChannel &c : channels) {
        if (c.name != idOrName)
            continue;
        if (byName)
            return nullptr; // ambiguous: the caller reports it by id
        byName = &c;
    }
    return byName;
}

std::optional<std::string> ChannelCatalogue::property(const std::string &key) const
{
    for (const SourceProperty &p : metadata)
        if (p.key == key)
            return p.value;
    return std::nullopt;
}

std::optional<std::string> readerOption(const ReaderOptions &options, std::string_view key)
{
    for (const SourceProperty &p : options)
        if (p.key == key)
            return p.value;
    return std::nullopt;
}

Run RunReader::readNative(const QString &path) const
{
    throw InputError({path.toStdString(), 0, 0, {}},
                     displayName() + " files need an import profile to become a run");
}

std::optional<double> sampleIntervalFrom(double value, bool isRate)
{
    if (!(value > 0.0))
        return std::nullopt;
    const double dt_s = isRate ? 1.0 / value : value;
    if (!std::isfinite(dt_s))
        return std::nullopt;
    return dt_s;
}

double previewMean(std::span<const double> values)
{
    const auto n = static_cast<double>(values.size());
    double sum = 0.0;
    for (const double x : values)
        sum += x;
    if (std::isfinite(sum))
        return sum / n;
    // Each term is at most the largest magnitude over n, so this sum cannot overflow; the
    // rounding of n terms could still step past the values' range, hence the clamp.
    sum = 0.0;
    for (const double x : values)
        sum += x / n;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return std::clamp(sum, *lo, *hi);
}

std::vector<ChannelPreview> RunReader::preview(const QString &path,
                                               const ChannelCatalogue &catalogue,
                                               const ReaderOptions &options, std::size_t firstCount,
                                               std::int64_t fullReadLimit_bytes) const
{
    std::vector<ChannelPreview> out;
    out.reserve(catalogue.channels.size());
    for (const SourceChannel &c : catalogue.channels)
        out.push_back({c.id, {}, std::nullopt, std::nullopt});
    if (QFileInfo(path).size() > fullReadLimit_bytes)
        return out;
    std::vector<std::string> ids;
    for (const SourceChannel &c : catalogue.channels)
        ids.push_back(c.id);
    const std::vector<ChannelData> data = read(path, ids, options);
    for (std::size_t i = 0; i < data.size() && i < out.size(); ++i) {
        const std::vector<double> &v = data[i].values;
        out[i].first.assign(
            v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(firstCount, v.size())));
        if (!v.empty()) {
            out[i].last = v.back();
            out[i].mean = previewMean(v);
        }
    }
    return out;
}

namespace {

std::string lowerExtension(std::string_view fileName)
{
    const std::size_t slash = fileName.find_last_of("/\\");
    const std::string_view base =
        slash == std::string_view::npos ? fileName : fileName.substr(slash + 1);
    const std::size_t dot = base.rfind('.');
    if (dot == std::string_view::npos || dot == 0)
        return {};
    std::string ext(base.substr(dot + 1));
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

ReaderRegistry::ReaderRegistry()
{
    // Order matters only for ties in sniff(): the native format first.
    m_readers.push_back(makeRunCsvReader());
    m_readers.push_back(makeDelimitedTextReader());
    m_readers.push_back(makeUff58Reader());
    m_readers.push_back(makeTdmsReader());
    m_readers.push_back(makeAudioReader());
    m_readers.push_back(makeHdf5Reader());
    m_readers.push_back(makeMatReader());
}

const ReaderRegistry &ReaderRegistry::instance()
{
    static const ReaderRegistry registry;
    return registry;
}

const RunReader *ReaderRegistry::find(std::string_view name) const
{
    for (const auto &r : m_readers)
        if (r->name() == name)
            return r.get();
    return nullptr;
}

const RunReader &ReaderRegistry::detect(const QString &path) const
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError({path.toStdString(), 0, 0, {}},
                         "cannot open file: " + file.errorString().toStdString());
    const QByteArray head = file.read(static_cast<qint64>(kSniffBytes));
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte *>(head.constData()),
                                           static_cast<std::size_t>(head.size()));
    const std::string fileName = QFileInfo(path).fileName().toStdString();
    const RunReader *best = nullptr;
    int bestScore = 0;
    for (const auto &r : m_readers) {
        const int score = r->sniff(bytes, fileName);
        if (score > bestScore) {
            best = r.get();
            bestScore = score;
        }
    }
    if (!best) {
        std::string known;
        for (const std::string &e : allExtensions())
            known += (known.empty() ? "." : ", .") + e;
        throw InputError({path.toStdString(), 0, 0, {}},
                         "no reader recognises this file (known formats: " + known + ")");
    }
    return *best;
}

std::vector<std::string> ReaderRegistry::allExtensions() const
{
    std::vector<std::string> all;
    for (const auto &r : m_readers)
        for (const std::string &e : r->extensions())
            if (std::find(all.begin(), all.end(), e) == all.end())
                all.push_back(e);
    return all;
}

std::vector<FileFilter> ReaderRegistry::fileFilters() const
{
    std::vector<FileFilter> filters;
    FileFilter all{"All supported files", {}};
    for (const std::string &e : allExtensions())
        all.patterns.push_back("*." + e);
    filters.push_back(std::move(all));
    for (const auto &r : m_readers) {
        FileFilter f{r->displayName(), {}};
        for (const std::string &e : r->extensions())
            f.patterns.push_back("*." + e);
        filters.push_back(std::move(f));
    }
    return filters;
}

bool ReaderRegistry::hasKnownExtension(std::string_view fileName) const
{
    const std::string ext = lowerExtension(fileName);
    if (ext.empty())
        return false;
    const std::vector<std::string> all = allExtensions();
    return std::find(all.begin(), all.end(), ext) != all.end();
}

} // namespace torsion::core
