// Universal File Format dataset 58 ("function at nodal DOF"), ASCII and the 58b binary variant,
// behind the registry. Written from the public description of dataset 58 (records 1-12) and of
// the 58b identifier line (I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12: byte ordering, floating-point
// format, number of ASCII lines following, number of bytes following).
//
// Decisions where the description leaves room (also in the reader's report):
//  - A file is a sequence of datasets, each "    -1" / number / records / "    -1". Blank lines
//    between datasets are tolerated; anything else outside a dataset is an error. The delimiter
//    is any line whose trimmed text is "-1".
//  - Dataset 151 (header) becomes file metadata; every other dataset that is not 58 / 58b is
//    skipped with one catalogue warning per dataset number. Foreign binary datasets ("2414b")
//    are skipped by the byte count of their identifier line, which the 58b description says
//    stays the same for every binary dataset.
//  - Channel id: the name when unique in the file, else "record N/name" with N the 1-based index
//    of the dataset among all datasets of the file (the same N as in error messages). The name
//    is ID line 1 (record 1), or "<response entity or 'node'> <node> <direction>" when ID line
//    1 is empty or "NONE". Names and labels that are not valid UTF-8 are read as Latin-1.
//  - Unit: the ordinate numerator units label (record 9), "num/den" when the ordinate
//    denominator label (record 10) is set; "NONE" counts as empty.
//  - Abscissa: a time when its units label (record 8) is a time unit of the unit table ("s",
//    "ms", "us", ...; converted to s), or when it is empty / "NONE" and the function is a time
//    response (type 1) or the abscissa's specific data type is 17 (time): then seconds are
//    assumed. Even spacing with a time abscissa gives dt_s / start_s; uneven spacing gives
//    ChannelData::abscissa_s (converted to s). Any other abscissa (Hz, deg, an unknown label)
//    is not converted: the channel has its own abscissa (even spacing expanded to
//    min + i * increment) in the file's abscissa unit, and the catalogue warns. An abscissa a
//    double cannot hold, in its unit or in seconds (1e307 min), or an even time step that
//    vanishes in seconds (1e-320 ns), is an error naming record 7 or the value in record 12.
//  - Complex ordinates (data types 5, 6: spectra, FRFs) are listed with their properties and a
//    warning; reading one is an InputError (TorsionBench analyses real time histories).
//  - 58b: byte ordering 1 = little endian, 2 = big endian, anything else is an error;
//    floating-point format 2 = IEEE 754 only (1 = DEC VMS and 3 = IBM 370 are refused); exactly
//    11 ASCII lines (records 1-11). The declared byte count must equal what record 7 implies.
//    For double-precision uneven data the abscissa may be 4 bytes (like the ASCII E13.5 field)
//    or 8 bytes (as several writers do): the byte count decides, 12 or 16 bytes per pair (20 or
//    24 per complex triple). The "    -1" line follows the binary data, optionally after one
//    LF or CRLF.
//  - ASCII record 12 is read as a sequence of numbers, not by columns: blanks separate fields,
//    a sign right after an exponent starts the next field (touching fixed-width fields), the
//    Fortran forms "1.5D+03" and "1.50000-100" (exponent without the letter) are accepted. The
//    count must equal what record 7 declares.
//  - Line numbers in messages count every LF of the file, also those inside binary data.

#include "Uff58Format.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace torsion::core {

namespace {

using namespace uff58;

// ------------------------------------------------------------------------------------------
// Catalogue

void describe(Function &f)
{
    const Axis &x = f.axes[0];
    if (const auto u = findUnit(x.unit, Dimension::Time)) {
        f.timeAbscissa = true;
        f.abscissaFactor_s = u->factor;
    } else if (x.unit.empty() && (f.functionType == 1 || x.specificType == 17)) {
        f.timeAbscissa = true;
        f.abscissaFactor_s = 1.0;
    }
    f.name = labelField(f.idLines[0]);
    if (f.name.empty())
        f.name = (f.responseEntity.empty() ? std::string("node") : f.responseEntity) + " " +
                 std::to_string(f.responseNode) + " " + directionText(f.responseDirection);
    f.unit = f.axes[1].unit;
    if (!f.axes[2].unit.empty())
        f.unit += "/" + f.axes[2].unit;
}

/// An even abscissa must stay within the double range from its first value to its last, in the
/// file's unit and in seconds, and a time step must not vanish in seconds (1e-320 ns): else the
/// catalogue would list an infinite start or step, or a zero one.
void checkEvenAbscissa(const Source &src, const Function &f)
{
    if (!f.even || f.count == 0)
        return;
    const double factor = f.timeAbscissa ? f.abscissaFactor_s : 1.0;
    const double last = f.abscissaMin + static_cast<double>(f.count - 1) * f.abscissaIncrement;
    const bool inRange = std::isfinite(last) && std::isfinite(f.abscissaMin * factor) &&
                         std::isfinite(last * factor);
    const bool stepVanishes =
        f.timeAbscissa && f.count > 1 && !(f.abscissaIncrement * factor > 0.0);
    if (inRange && !stepVanishes)
        return;
    const std::string field = f.where() + " record 7";
    const std::string unit = f.axes[0].unit.empty() ? std::string() : " " + f.axes[0].unit;
    src.fail(f.record7Line, field,
             field + ": the even abscissa from " + numberText(f.abscissaMin) + " by " +
                 numberText(f.abscissaIncrement) + unit + " over " + std::to_string(f.count) +
                 " values " +
                 (inRange ? "has a step of 0 s when converted to seconds; expected a positive step"
                          : "leaves the range of a double (in its unit or converted to seconds)"));
}

QuantityGuess guessOf(const std::string &unit)
{
    const auto u = findUnit(unit);
    if (u && u->dimension == Dimension::Time)
        return QuantityGuess::Time;
    return guessFromUnit(unit);
}

void addAxisProperties(std::vector<SourceProperty> &p, const char *prefix, const Axis &a)
{
    const std::string s(prefix);
    p.push_back({s + "_specific_data_type", std::to_string(a.specificType)});
    p.push_back({s + "_length_exponent", std::to_string(a.lengthExp)});
    p.push_back({s + "_force_exponent", std::to_string(a.forceExp)});
    p.push_back({s + "_temperature_exponent", std::to_string(a.temperatureExp)});
    p.push_back({s + "_label", a.label});
    p.push_back({s + "_unit", a.unit});
}

SourceChannel channelOf(const Function &f)
{
    SourceChannel c;
    c.id = f.id;
    c.group = "record " + std::to_string(f.dataset);
    c.name = f.name;
    c.unit = f.unit;
    c.samples = f.count;
    if (f.timeAbscissa && f.even) {
        c.dt_s = f.abscissaIncrement * f.abscissaFactor_s;
        c.start_s = f.abscissaMin * f.abscissaFactor_s;
    } else {
        c.hasOwnAbscissa = true;
    }
    c.guess = guessOf(f.unit);
    auto &p = c.properties;
    p.push_back({"format", f.binary ? "58b" : "58"});
    p.push_back({"dataset", std::to_string(f.dataset)});
    for (std::size_t i = 0; i < 5; ++i)
        p.push_back({"id_line_" + std::to_string(i + 1), f.idLines[i]});
    p.push_back({"function_type",
                 std::to_string(f.functionType) + " (" + functionTypeName(f.functionType) + ")"});
    p.push_back({"function_id", std::to_string(f.functionId)});
    p.push_back({"version", std::to_string(f.version)});
    p.push_back({"load_case", std::to_string(f.loadCase)});
    p.push_back({"response_entity", f.responseEntity});
    p.push_back({"response_node", std::to_string(f.responseNode)});
    p.push_back({"response_direction", std::to_string(f.responseDirection) + " (" +
                                           directionText(f.responseDirection) + ")"});
    p.push_back({"reference_entity", f.referenceEntity});
    p.push_back({"reference_node", std::to_string(f.referenceNode)});
    p.push_back({"reference_direction", std::to_string(f.referenceDirection) + " (" +
                                            directionText(f.referenceDirection) + ")"});
    p.push_back({"ordinate_data_type", std::to_string(static_cast<int>(f.ordinate)) + " (" +
                                           ordinateName(f.ordinate) + ")"});
    p.push_back({"abscissa_spacing", f.even ? "1 (even)" : "0 (uneven)"});
    p.push_back({"abscissa_minimum", numberText(f.abscissaMin)});
    p.push_back({"abscissa_increment", numberText(f.abscissaIncrement)});
    p.push_back({"z_axis_value", numberText(f.zValue)});
    addAxisProperties(p, "abscissa", f.axes[0]);
    addAxisProperties(p, "ordinate", f.axes[1]);
    addAxisProperties(p, "ordinate_denominator", f.axes[2]);
    addAxisProperties(p, "z_axis", f.axes[3]);
    if (f.binary) {
        p.push_back({"byte_order", f.bigEndian ? "2 (big endian)" : "1 (little endian)"});
        p.push_back({"binary_bytes", std::to_string(f.binaryBytes)});
    }
    if (c.hasOwnAbscissa)
        p.push_back({"abscissa_values_unit", f.timeAbscissa ? "s" : f.axes[0].unit});
    return c;
}

struct Parsed
{
    Scan scan;
    ChannelCatalogue catalogue;
};

Parsed parse(const Source &src, const std::string &readerName)
{
    Parsed out;
    out.scan = scanFile(src);
    std::map<std::string, int> names;
    for (Function &f : out.scan.functions) {
        describe(f);
        checkEvenAbscissa(src, f);
        ++names[f.name];
    }
    ChannelCatalogue &cat = out.catalogue;
    cat.reader = readerName;
    cat.file = src.path;
    cat.metadata = out.scan.metadata;
    cat.metadata.push_back({"datasets", std::to_string(out.scan.datasets)});
    for (Function &f : out.scan.functions) {
        f.id = names[f.name] == 1 ? f.name : "record " + std::to_string(f.dataset) + "/" + f.name;
        cat.channels.push_back(channelOf(f));
        if (f.complex())
            cat.warnings.push_back(f.where() + " ('" + f.id + "'): " + ordinateName(f.ordinate) +
                                   " ordinate (" + functionTypeName(f.functionType) +
                                   ") is listed but cannot be read: only real functions are");
        else if (!f.timeAbscissa)
            cat.warnings.push_back(
                f.where() + " ('" + f.id + "'): the abscissa is not a time (units label '" +
                f.axes[0].unit + "', function type " + std::to_string(f.functionType) + " " +
                functionTypeName(f.functionType) +
                "): its values are given as the channel's own abscissa, not converted");
    }
    for (const std::string &w : out.scan.warnings)
        cat.warnings.push_back(w);
    return out;
}

const Function &functionFor(const Source &src, const Parsed &parsed, const std::string &id)
{
    const SourceChannel *c = parsed.catalogue.find(id);
    if (!c) {
        std::string known;
        for (const SourceChannel &k : parsed.catalogue.channels)
            known += (known.empty() ? "'" : ", '") + k.id + "'";
        src.fail(0, id,
                 "no channel '" + id + "' in the file (channels: " +
                     (known.empty() ? std::string("none") : known) + ")");
    }
    for (const Function &f : parsed.scan.functions)
        if (f.id == c->id)
            return f;
    src.fail(0, id, "no channel '" + id + "' in the file");
}

class Uff58Reader final : public RunReader
{
public:
    std::string name() const override { return "uff58"; }
    std::string displayName() const override { return "UFF 58 / 58b (universal file)"; }
    std::vector<std::string> extensions() const override { return {"uff", "unv", "uf", "58"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const std::string_view text(reinterpret_cast<const char *>(head.data()), head.size());
        std::size_t pos = 0;
        std::vector<std::string_view> lines;
        while (pos < text.size() && lines.size() < 2) {
            const std::size_t nl = text.find('\n', pos);
            const std::string_view l =
                text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
            pos = nl == std::string_view::npos ? text.size() : nl + 1;
            if (!trim(l).empty() || !lines.empty())
                lines.push_back(l);
        }
        int score = 0;
        if (lines.size() == 2 && isDelimiter(lines[0])) {
            const std::vector<std::string_view> tok = splitBlanks(lines[1]);
            std::string_view number = tok.empty() ? std::string_view() : tok[0];
            if (!number.empty() && (number.back() == 'b' || number.back() == 'B'))
                number.remove_suffix(1);
            if (const auto n = parseInteger(number); n && *n > 0)
                score = (*n == 58 || *n == 151 || *n == 164) ? 95 : 80;
        }
        if (score == 0) {
            std::string ext;
            const std::size_t dot = fileName.rfind('.');
            if (dot != std::string_view::npos)
                for (const char c : fileName.substr(dot + 1))
                    ext += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            const std::vector<std::string> exts = extensions();
            if (std::find(exts.begin(), exts.end(), ext) != exts.end())
                score = 20;
        }
        return score;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        return parse(src, name()).catalogue;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        const Parsed parsed = parse(src, name());
        std::vector<const Function *> wanted;
        if (ids.empty())
            for (const Function &f : parsed.scan.functions)
                wanted.push_back(&f);
        else
            for (const std::string &id : ids)
                wanted.push_back(&functionFor(src, parsed, id));
        std::vector<ChannelData> out(wanted.size());
        for (std::size_t i = 0; i < wanted.size(); ++i)
            decode(src, *wanted[i], out[i], wanted[i]->count);
        return out;
    }

    std::vector<ChannelPreview> preview(const QString &path, const ChannelCatalogue &catalogue,
                                        const ReaderOptions &, std::size_t firstCount,
                                        std::int64_t fullReadLimit_bytes) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        const Parsed parsed = parse(src, name());
        std::vector<ChannelPreview> out;
        for (const SourceChannel &c : catalogue.channels) {
            ChannelPreview pv{c.id, {}, std::nullopt, std::nullopt};
            const Function &f = functionFor(src, parsed, c.id);
            if (!f.complex()) {
                const bool whole =
                    static_cast<std::int64_t>(f.dataEnd - f.dataBegin) <= fullReadLimit_bytes;
                ChannelData d;
                decode(
                    src, f, d,
                    whole ? f.count
                          : std::min<std::int64_t>(f.count, static_cast<std::int64_t>(firstCount)));
                pv.first.assign(d.values.begin(),
                                d.values.begin() + static_cast<std::ptrdiff_t>(
                                                       std::min(firstCount, d.values.size())));
                if (whole && !d.values.empty()) {
                    pv.last = d.values.back();
                    pv.mean = previewMean(d.values);
                } else if (f.binary && f.count > 0) {
                    // Binary data seek: the last value directly.
                    const std::size_t yBytes = f.doublePrecision() ? 8 : 4;
                    const bool swap = f.bigEndian != (std::endian::native == std::endian::big);
                    const char *p = src.data + f.dataEnd - yBytes;
                    const double last =
                        yBytes == 4 ? loadValue<float>(p, swap) : loadValue<double>(p, swap);
                    if (std::isfinite(last))
                        pv.last = last;
                }
            }
            out.push_back(std::move(pv));
        }
        return out;
    }
};

} // namespace

std::unique_ptr<RunReader> makeUff58Reader()
{
    return std::make_unique<Uff58Reader>();
}

} // namespace torsion::core
