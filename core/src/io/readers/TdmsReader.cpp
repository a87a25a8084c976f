// NI TDMS (TDM Streaming, file format versions 4712 and 4713) behind the reader registry, written
// from NI's published description of the TDMS internal structure and of DAQmx raw data.
//
// Decisions where the description leaves room (see also the `///` notes below):
//  - The lead-in's ToC mask is read little-endian (the flag that says "big endian" lives in it);
//    version, next-segment and raw-data offsets, metadata and raw data in the segment's order.
//  - A next-segment offset of 0xFFFFFFFFFFFFFFFF (writer did not close the file) means "to the end
//    of the file", with a catalogue warning. A segment whose metadata is complete but whose raw
//    data the file cuts short keeps its whole chunks (warning naming the segment). A raw-data
//    offset past the end of the file (metadata cut or a lying lead-in) is an InputError.
//  - String and complex channels are not listed (catalogue warning); read() of one by id is an
//    InputError saying it holds text / complex numbers.
//  - Timestamp channels are given in seconds since the channel's first sample (exact integer
//    arithmetic, no loss at 1904-epoch magnitudes); property "time_zero" holds that first sample
//    as ISO 8601 UTC text.
//  - File properties -> catalogue metadata with their own key; group properties -> metadata as
//    "<group name>/<property name>"; channel properties -> channel properties, file order, a later
//    segment's value replacing an earlier one in place.
//  - Ids: the channel name when no other channel object of the file has it, else "group/name";
//    the TDMS path when even that collides.
//  - NI_Scale chains: applied to DAQmx channels always, to other channels when
//    NI_Scaling_Status is "unscaled". Final scale = NI_Scale[NI_Number_Of_Scales - 1]; a scale
//    without a Scale_Type is the DAQmx scaler with that scale id. Linear and Polynomial only.
//  - DAQmx digital line scaler: bit (raw bit offset % 8) of the byte at (raw bit offset / 8) in
//    the scaler's raw buffer stride. Several raw buffers (one per device) follow one another in a
//    chunk: buffer b starts after count x width[k] bytes of every buffer k < b. DAQmx and plain
//    raw data in one segment are refused.
//  - A raw data index length must be exactly 20 (28 for strings); array dimension must be 1.
//  - Incremental metadata: an object listed with 0xFFFFFFFF in a segment without kTocNewObjList
//    stays in the object list without data in that segment (and in following segments without
//    metadata); objects not listed keep their index; new objects are appended in file order.
//  - A channel keeps one tdsDataType throughout; a change is an InputError.
//  - wf_increment becomes dt_s only when wf_xunit_string is absent, empty or "s".
//  - NaN / infinite samples are refused (InputError naming the channel and sample index): the
//    rest of TorsionBench relies on finite samples.
#include "../NumberText.h"
#include "TdmsFormat.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace torsion::core {

namespace {

using namespace tdms;

/// Converts `n` values of element type `e` at `src` (successive values `stride` bytes apart).
/// `bit` >= 0: digital line, value = that bit of the first byte of each value.
void convert(const std::uint8_t *src, std::int64_t stride, Elem e, bool be, int bit,
             const Stamp &origin, double *dst, std::int64_t n)
{
    if (bit >= 0) {
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = static_cast<double>((src[i * stride] >> bit) & 1u);
        return;
    }
    auto loop = [&](auto tag) {
        using T = decltype(tag);
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = static_cast<double>(loadAs<T>(src + i * stride, be));
    };
    switch (e) {
    case Elem::I8:
        return loop(std::int8_t{});
    case Elem::I16:
        return loop(std::int16_t{});
    case Elem::I32:
        return loop(std::int32_t{});
    case Elem::I64:
        return loop(std::int64_t{});
    case Elem::U8:
        return loop(std::uint8_t{});
    case Elem::U16:
        return loop(std::uint16_t{});
    case Elem::U32:
        return loop(std::uint32_t{});
    case Elem::U64:
        return loop(std::uint64_t{});
    case Elem::F32:
        return loop(float{});
    case Elem::F64:
        return loop(double{});
    case Elem::Bool:
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = src[i * stride] != 0 ? 1.0 : 0.0;
        return;
    case Elem::Time:
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = secondsBetween(loadStamp(src + i * stride, be), origin);
        return;
    }
}

// --- values -----------------------------------------------------------------------------------

/// Reserves `n` values; for large channels asks Linux for transparent huge pages, so that the
/// first touch of the output costs one page fault per 2 MiB instead of one per 4 KiB (the
/// dominant cost of reading a large file from the page cache). A hint only.
void reserveLarge(std::vector<double> &v, std::int64_t n)
{
    v.reserve(static_cast<std::size_t>(n));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = 2u << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + static_cast<std::uintptr_t>(n) * sizeof(double);
    const std::uintptr_t lo = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t hi = end & ~(kHuge - 1);
    if (n >= (1 << 20) && hi > lo)
        (void)madvise(reinterpret_cast<void *>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

/// Reads values [first, first + n) of `stream` into `out` (converted to double).
void readStream(BinFile &f, const Stream &stream, std::int64_t first, std::int64_t n,
                const Stamp &origin, std::vector<double> &out)
{
    // Values are appended piece by piece (at most kPieceValues at once), so that the vector's
    // fresh pages are touched once, while the piece is in cache, and never zero-filled in bulk.
    constexpr std::int64_t kPieceValues = 1 << 17;
    std::vector<std::uint8_t> window;
    std::int64_t runStart = 0; // flat index of the run's first value
    for (const ValueRun &r : stream.runs) {
        const std::int64_t runTotal = r.count * r.chunks;
        const std::int64_t lo = std::max(first, runStart);
        const std::int64_t hi = std::min(first + n, runStart + runTotal);
        runStart += runTotal;
        if (lo >= hi)
            continue;
        const int size = elemSize(r.elem);
        const bool packed = r.bit < 0 && r.stride == size;
        auto at = [&](std::int64_t k) { // file byte of value k of this run
            return r.offset + (k / r.count) * r.chunkStride + (k % r.count) * r.stride;
        };
        std::int64_t k = lo - (runStart - runTotal);
        const std::int64_t kEnd = hi - (runStart - runTotal);
        while (k < kEnd) {
            const std::int64_t inChunk = r.count - k % r.count;
            if (packed && size <= 8 && std::min(inChunk, kEnd - k) >= 2048) {
                // One bulk read into the tail of the destination, converted front to back in
                // place (a value is never overwritten before it is converted).
                const std::int64_t m = std::min({inChunk, kEnd - k, kPieceValues});
                const std::size_t old = out.size();
                out.resize(old + static_cast<std::size_t>(m));
                double *dst = out.data() + old;
                auto *bytes = reinterpret_cast<std::uint8_t *>(dst);
                std::uint8_t *raw = bytes + m * (8 - size);
                f.readAt(at(k), raw, m * size);
                if (r.elem == Elem::F64 && !r.bigEndian) {
                    // already doubles in place
                } else {
                    convert(raw, size, r.elem, r.bigEndian, -1, origin, dst, m);
                }
                k += m;
                continue;
            }
            // Windowed gather: whole chunks when they are small, pieces of a chunk otherwise.
            std::int64_t m;
            if (r.count * r.stride > kWindowBytes)
                m = std::min(
                    {inChunk, kEnd - k, std::max<std::int64_t>(1, kWindowBytes / r.stride)});
            else
                m = std::min(kEnd - k,
                             inChunk + std::max<std::int64_t>(0, kWindowBytes / r.chunkStride - 1) *
                                           r.count);
            m = std::min(m, kPieceValues);
            const std::size_t old = out.size();
            out.resize(old + static_cast<std::size_t>(m));
            double *dst = out.data() + old;
            const std::int64_t spanStart = at(k);
            const std::int64_t spanEnd = at(k + m - 1) + (r.bit >= 0 ? 1 : size);
            window.resize(static_cast<std::size_t>(spanEnd - spanStart));
            f.readAt(spanStart, window.data(), spanEnd - spanStart);
            std::int64_t j = 0;
            while (j < m) {
                const std::int64_t c = (k + j) / r.count;
                const std::int64_t i = (k + j) % r.count;
                const std::int64_t len = std::min(m - j, r.count - i);
                const std::uint8_t *src =
                    window.data() + (r.offset + c * r.chunkStride + i * r.stride - spanStart);
                convert(src, r.stride, r.elem, r.bigEndian, r.bit, origin, dst + j, len);
                j += len;
            }
            k += m;
        }
    }
}

/// One scale of an NI_Scale chain.
struct Scale
{
    enum class Kind { Scaler, Linear, Polynomial } kind = Kind::Linear;
    double slope = 1.0;
    double intercept = 0.0;
    std::vector<double> coefficients;
    std::int64_t input = -1; ///< -1: raw data
};

std::optional<double> numberProperty(const Object &o, const std::string &key)
{
    const std::string *v = o.property(key);
    double x = 0.0;
    if (!v || detail::parseDouble(*v, x) != detail::NumberStatus::Ok)
        return std::nullopt;
    return x;
}

/// The channel's scale chain; empty when no scaling applies. Sets `problem` (and returns empty)
/// when the chain cannot be applied.
std::vector<Scale> scaleChain(const Object &o, std::string &problem)
{
    problem.clear();
    const std::string *countText = o.property("NI_Number_Of_Scales");
    if (!countText)
        return {};
    if (!o.daqmx) {
        const std::string *status = o.property("NI_Scaling_Status");
        if (!status || *status != "unscaled")
            return {};
    }
    const std::optional<double> count = numberProperty(o, "NI_Number_Of_Scales");
    if (!count || *count < 1 || *count > 1000 || *count != std::floor(*count)) {
        problem = "NI_Number_Of_Scales '" + *countText + "' (expected a whole number 1..1000)";
        return {};
    }
    std::vector<Scale> chain(static_cast<std::size_t>(*count));
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const std::string prefix = "NI_Scale[" + std::to_string(k) + "]_";
        const std::string *type = o.property(prefix + "Scale_Type");
        Scale &s = chain[k];
        auto inputOf = [&](const std::string &key) -> bool {
            const std::optional<double> v = numberProperty(o, key);
            if (!v) {
                s.input = -1;
                return true;
            }
            if (*v < 0 || *v == static_cast<double>(kRawInputSource)) {
                s.input = -1;
                return true;
            }
            if (*v != std::floor(*v) || *v >= static_cast<double>(chain.size())) {
                problem = key + " = " + detail::formatDouble(*v) + " (expected a scale index < " +
                          std::to_string(chain.size()) + " or 4294967295 for raw data)";
                return false;
            }
            s.input = static_cast<std::int64_t>(*v);
            return true;
        };
        if (!type) {
            const bool hasScaler = std::any_of(o.streams.begin(), o.streams.end(),
                                               [&](const Stream &x) { return x.scaleId == k; });
            if (!o.daqmx || !hasScaler) {
                problem = "NI_Scale[" + std::to_string(k) + "] has no Scale_Type" +
                          (o.daqmx ? " and no DAQmx scaler has scale id " + std::to_string(k) : "");
                return {};
            }
            s.kind = Scale::Kind::Scaler;
            s.input = static_cast<std::int64_t>(k);
        } else if (*type == "Linear") {
            s.kind = Scale::Kind::Linear;
            const auto slope = numberProperty(o, prefix + "Linear_Slope");
            const auto icpt = numberProperty(o, prefix + "Linear_Y_Intercept");
            if (!slope || !icpt) {
                problem = "NI_Scale[" + std::to_string(k) +
                          "] (Linear) lacks a numeric Linear_Slope or Linear_Y_Intercept";
                return {};
            }
            s.slope = *slope;
            s.intercept = *icpt;
            if (!inputOf(prefix + "Linear_Input_Source"))
                return {};
        } else if (*type == "Polynomial") {
            s.kind = Scale::Kind::Polynomial;
            const auto n = numberProperty(o, prefix + "Polynomial_Coefficients_Size");
            if (!n || *n < 1 || *n > 64 || *n != std::floor(*n)) {
                problem = "NI_Scale[" + std::to_string(k) +
                          "] (Polynomial) lacks Polynomial_Coefficients_Size 1..64";
                return {};
            }
            for (int i = 0; i < static_cast<int>(*n); ++i) {
                const auto ci = numberProperty(o, prefix + "Polynomial_Coefficients[" +
                                                      std::to_string(i) + "]");
                if (!ci) {
                    problem = "NI_Scale[" + std::to_string(k) + "] lacks Polynomial_Coefficients[" +
                              std::to_string(i) + "]";
                    return {};
                }
                s.coefficients.push_back(*ci);
            }
            if (!inputOf(prefix + "Polynomial_Input_Source"))
                return {};
        } else {
            problem = "NI_Scale[" + std::to_string(k) + "]_Scale_Type '" + *type +
                      "' is not supported (supported: Linear, Polynomial)";
            return {};
        }
    }
    // Cycles: follow every chain at most chain.size() steps.
    for (std::size_t k = 0; k < chain.size(); ++k) {
        std::int64_t at = static_cast<std::int64_t>(k);
        std::size_t steps = 0;
        while (at >= 0 && chain[static_cast<std::size_t>(at)].kind != Scale::Kind::Scaler) {
            at = chain[static_cast<std::size_t>(at)].input;
            if (++steps > chain.size()) {
                problem = "NI_Scale input sources form a cycle through NI_Scale[" +
                          std::to_string(k) + "]";
                return {};
            }
        }
        if (at < 0 && o.daqmx && o.streams.size() != 1) {
            problem = "NI_Scale[" + std::to_string(k) +
                      "] takes raw data, but the DAQmx channel has " +
                      std::to_string(o.streams.size()) + " scalers (expected a scale id)";
            return {};
        }
    }
    return chain;
}

/// A listed (numeric) channel of the layout.
struct Listed
{
    std::size_t object = 0;
    std::string id;
};

bool readable(const Object &o)
{
    if (!o.channel)
        return false;
    if (!o.dataType)
        return true; // a channel without data: listed with 0 samples
    if (o.daqmx)
        return true;
    const std::optional<TdsType> t = tdsType(*o.dataType);
    return t && t->elem;
}

std::vector<Listed> listedChannels(const Layout &L)
{
    std::map<std::string, int> nameCount;
    for (const Object &o : L.objects)
        if (o.channel)
            ++nameCount[o.name];
    std::vector<Listed> out;
    std::map<std::string, int> idCount;
    for (std::size_t i = 0; i < L.objects.size(); ++i) {
        const Object &o = L.objects[i];
        if (!o.channel)
            continue;
        const std::string id = nameCount[o.name] == 1 ? o.name : o.groupName + "/" + o.name;
        ++idCount[id];
        out.push_back({i, id});
    }
    for (Listed &l : out)
        if (idCount[l.id] > 1)
            l.id = L.objects[l.object].path;
    return out;
}

std::int64_t totalOf(const Object &o)
{
    return o.streams.empty() ? 0 : o.streams.front().total;
}

class ValueReader
{
public:
    ValueReader(BinFile &f, const Layout &L) : m_file(f), m_layout(L) {}

    /// The first timestamp of a timestamp channel (origin of its seconds).
    Stamp origin(const Object &o)
    {
        if (!o.dataType || *o.dataType != 0x44 || o.streams.empty() ||
            o.streams.front().runs.empty())
            return {};
        const ValueRun &r = o.streams.front().runs.front();
        std::uint8_t b[16];
        m_file.readAt(r.offset, b, 16);
        return loadStamp(b, r.bigEndian);
    }

    /// Values [first, first + n) of channel `o` in its scaled unit; InputError for values that
    /// are not finite or a scale chain that cannot be applied.
    std::vector<double> values(const Object &o, const std::string &id, std::int64_t first,
                               std::int64_t n)
    {
        std::string problem;
        const std::vector<Scale> chain = scaleChain(o, problem);
        if (!problem.empty())
            throw InputError({m_layout.file, 0, 0, id},
                             "channel '" + o.path + "': " + problem + "; cannot give its values");
        std::vector<double> out;
        if (n <= 0)
            return out;
        // Every value occupies at least one byte of the file (a digital line: one stride).
        if (first < 0 || n > m_layout.fileSize || first > totalOf(o) - n)
            throw InputError({m_layout.file, 0, 0, id},
                             "channel '" + o.path + "': values " + std::to_string(first) + ".." +
                                 std::to_string(first + n) + " requested, the index gives " +
                                 std::to_string(totalOf(o)) + " in a file of " +
                                 std::to_string(m_layout.fileSize) + " bytes");
        const Stamp t0 = origin(o);
        if (chain.empty()) {
            reserveLarge(out, n);
            if (!o.streams.empty())
                readStream(m_file, o.streams.front(), first, n, t0, out);
        } else {
            std::map<std::int64_t, std::vector<double>> memo; // scale index (-1 raw) -> values
            out =
                evaluate(o, chain, static_cast<std::int64_t>(chain.size()) - 1, first, n, t0, memo);
        }
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!std::isfinite(out[i]))
                throw InputError({m_layout.file, 0, 0, id},
                                 "channel '" + o.path + "': value " +
                                     std::to_string(first + static_cast<std::int64_t>(i)) +
                                     " is not finite (" + (std::isnan(out[i]) ? "NaN" : "inf") +
                                     "); expected finite samples");
        return out;
    }

private:
    std::vector<double> streamValues(const Object &o, const Stream &s, std::int64_t first,
                                     std::int64_t n, const Stamp &t0)
    {
        std::vector<double> v;
        reserveLarge(v, n);
        readStream(m_file, s, first, n, t0, v);
        (void)o;
        return v;
    }

    std::vector<double> evaluate(const Object &o, const std::vector<Scale> &chain, std::int64_t k,
                                 std::int64_t first, std::int64_t n, const Stamp &t0,
                                 std::map<std::int64_t, std::vector<double>> &memo)
    {
        if (const auto it = memo.find(k); it != memo.end())
            return it->second;
        std::vector<double> v;
        if (k < 0) {
            v = streamValues(o, o.streams.front(), first, n, t0);
        } else {
            const Scale &s = chain[static_cast<std::size_t>(k)];
            if (s.kind == Scale::Kind::Scaler) {
                const auto st =
                    std::find_if(o.streams.begin(), o.streams.end(), [&](const Stream &x) {
                        return x.scaleId == static_cast<std::uint32_t>(k);
                    });
                v = streamValues(o, *st, first, n, t0);
            } else {
                v = evaluate(o, chain, s.input, first, n, t0, memo);
                if (s.kind == Scale::Kind::Linear) {
                    for (double &x : v)
                        x = s.slope * x + s.intercept;
                } else {
                    for (double &x : v) {
                        double y = 0.0;
                        for (auto c = s.coefficients.rbegin(); c != s.coefficients.rend(); ++c)
                            y = y * x + *c;
                        x = y;
                    }
                }
            }
        }
        memo[k] = v;
        return v;
    }

    BinFile &m_file;
    const Layout &m_layout;
};

QuantityGuess guessOf(const std::string &unit, bool timestamp)
{
    if (timestamp)
        return QuantityGuess::Time;
    const std::optional<UnitInfo> u = findUnit(unit);
    if (u && u->dimension == Dimension::Time)
        return QuantityGuess::Time;
    return guessFromUnit(unit);
}

class TdmsReader final : public RunReader
{
public:
    std::string name() const override { return "tdms"; }
    std::string displayName() const override { return "NI TDMS"; }
    std::vector<std::string> extensions() const override { return {"tdms"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const auto *p = reinterpret_cast<const std::uint8_t *>(head.data());
        if (head.size() >= 12 && std::memcmp(p, "TDSm", 4) == 0) {
            const bool be = loadAs<std::uint32_t>(p + 4, false) & kTocBigEndian;
            const std::uint32_t v = loadAs<std::uint32_t>(p + 8, be);
            const std::uint32_t w = loadAs<std::uint32_t>(p + 8, !be);
            return (v == 4712 || v == 4713 || w == 4712 || w == 4713) ? 100 : 60;
        }
        if (head.size() >= 4 && std::memcmp(p, "TDSh", 4) == 0)
            return 50; // an index file: claimed so that the user hears what it is
        std::string lower(fileName);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return lower.size() > 5 && lower.ends_with(".tdms") ? 20 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        BinFile f(path);
        const Layout L = parseLayout(f);
        ChannelCatalogue cat;
        cat.reader = name();
        cat.file = path.toStdString();
        cat.warnings = L.warnings;
        for (const Object &o : L.objects) {
            if (o.channel)
                continue;
            for (const SourceProperty &p : o.properties)
                cat.metadata.push_back({o.group ? o.groupName + "/" + p.key : p.key, p.value});
        }
        ValueReader values(f, L);
        for (const Listed &l : listedChannels(L)) {
            const Object &o = L.objects[l.object];
            if (!readable(o)) {
                cat.warnings.push_back("channel '" + o.path + "' holds " +
                                       tdsType(*o.dataType)->name +
                                       " values: not listed (TorsionBench reads numbers only)");
                continue;
            }
            cat.channels.push_back(describe(o, l.id, values, cat.warnings));
        }
        return cat;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        BinFile f(path);
        const Layout L = parseLayout(f);
        const std::vector<Listed> listed = listedChannels(L);
        std::vector<const Listed *> wanted;
        if (ids.empty()) {
            for (const Listed &l : listed)
                if (readable(L.objects[l.object]))
                    wanted.push_back(&l);
        } else {
            for (const std::string &id : ids)
                wanted.push_back(&resolve(L, listed, id));
        }
        ValueReader values(f, L);
        std::vector<ChannelData> out;
        for (const Listed *l : wanted) {
            const Object &o = L.objects[l->object];
            ChannelData d;
            d.id = l->id;
            d.values = values.values(o, l->id, 0, totalOf(o));
            const auto [dt, start] = waveform(o);
            d.dt_s = dt;
            d.start_s = start;
            out.push_back(std::move(d));
        }
        return out;
    }

    std::vector<ChannelPreview> preview(const QString &path, const ChannelCatalogue &catalogue,
                                        const ReaderOptions &, std::size_t firstCount,
                                        std::int64_t fullReadLimit_bytes) const override
    {
        BinFile f(path);
        const Layout L = parseLayout(f);
        const std::vector<Listed> listed = listedChannels(L);
        ValueReader values(f, L);
        std::vector<ChannelPreview> out;
        for (const SourceChannel &c : catalogue.channels) {
            const Listed &l = resolve(L, listed, c.id);
            const Object &o = L.objects[l.object];
            ChannelPreview p{c.id, {}, std::nullopt, std::nullopt};
            const std::int64_t total = totalOf(o);
            const auto headCount =
                std::min<std::int64_t>(total, static_cast<std::int64_t>(firstCount));
            p.first = values.values(o, l.id, 0, headCount);
            if (total > 0)
                p.last = values.values(o, l.id, total - 1, 1).front();
            if (total > 0 && bytesOf(o) <= fullReadLimit_bytes) {
                const std::vector<double> all = values.values(o, l.id, 0, total);
                p.mean = previewMean(all);
            }
            out.push_back(std::move(p));
        }
        return out;
    }

private:
    static bool digitalOnly(const Object &o)
    {
        for (const Stream &s : o.streams)
            for (const ValueRun &r : s.runs)
                if (r.bit < 0)
                    return false;
        return true;
    }

    static std::int64_t bytesOf(const Object &o)
    {
        std::int64_t bytes = 0;
        for (const Stream &s : o.streams)
            for (const ValueRun &r : s.runs)
                bytes += r.count * r.chunks * elemSize(r.elem);
        return bytes;
    }

    static const Listed &resolve(const Layout &L, const std::vector<Listed> &listed,
                                 const std::string &id)
    {
        const Listed *hit = nullptr;
        for (const Listed &l : listed)
            if (l.id == id)
                hit = &l;
        if (!hit) {
            int byName = 0;
            for (const Listed &l : listed)
                if (L.objects[l.object].name == id) {
                    hit = &l;
                    ++byName;
                }
            if (byName > 1)
                hit = nullptr;
        }
        if (!hit) {
            std::string known;
            for (const Listed &l : listed)
                if (readable(L.objects[l.object]))
                    known += (known.empty() ? "" : ", ") + l.id;
            throw InputError({L.file, 0, 0, id},
                             "no channel '" + id + "' in the file (channels: " + known + ")");
        }
        const Object &o = L.objects[hit->object];
        if (!readable(o))
            throw InputError({L.file, 0, 0, id},
                             "channel '" + o.path + "' holds " + tdsType(*o.dataType)->name +
                                 " values, not numbers: it cannot be read as samples");
        return *hit;
    }

    /// dt_s and start_s from wf_increment / wf_start_offset (when the x unit is seconds).
    static std::pair<std::optional<double>, double> waveform(const Object &o)
    {
        const std::optional<double> increment = numberProperty(o, "wf_increment");
        const std::optional<double> dt =
            increment ? sampleIntervalFrom(*increment, false) : std::nullopt;
        const std::string *xunit = o.property("wf_xunit_string");
        if (!dt || (xunit && !xunit->empty() && *xunit != "s"))
            return {std::nullopt, 0.0};
        const std::optional<double> start = numberProperty(o, "wf_start_offset");
        return {dt, start && std::isfinite(*start) ? *start : 0.0};
    }

    SourceChannel describe(const Object &o, const std::string &id, ValueReader &values,
                           std::vector<std::string> &warnings) const
    {
        SourceChannel c;
        c.id = id;
        c.group = o.groupName;
        c.name = o.name;
        c.samples = totalOf(o);
        c.properties = o.properties;
        const bool timestamp = o.dataType && *o.dataType == 0x44;
        if (const std::string *u = o.property("unit_string"))
            c.unit = *u;
        if (timestamp) {
            c.unit = "s";
            if (c.samples > 0)
                c.properties.push_back({"time_zero", isoText(values.origin(o))});
        }
        const auto [dt, start] = waveform(o);
        c.dt_s = dt;
        c.start_s = start;
        if (const std::optional<double> inc = numberProperty(o, "wf_increment"); inc && !dt)
            warnings.push_back("channel '" + o.path + "': wf_increment " +
                               detail::formatDouble(*inc) +
                               " not used as sample interval (expected > 0 in seconds)");
        c.guess = guessOf(c.unit, timestamp);
        std::string problem;
        const std::vector<Scale> chain = scaleChain(o, problem);
        if (!problem.empty())
            warnings.push_back("channel '" + o.path + "': " + problem + "; reading it will fail");
        else if (o.daqmx && chain.empty() && !digitalOnly(o))
            warnings.push_back("channel '" + o.path +
                               "': DAQmx raw data without NI_Scale properties: values are the "
                               "raw integer codes");
        return c;
    }
};

} // namespace

std::unique_ptr<RunReader> makeTdmsReader()
{
    return std::make_unique<TdmsReader>();
}

} // namespace torsion::core