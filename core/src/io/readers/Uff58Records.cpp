// The datasets of a universal file: the 58 / 58b header records 1-11, the extent of record 12,
// dataset 151 and skipped foreign datasets (Uff58Format.h; decisions in Uff58Reader.cpp).

#include "Uff58Format.h"

#include <torsion/core/Error.h>

#include <map>
#include <span>

namespace torsion::core::uff58 {

const char *functionTypeName(std::int64_t t)
{
    static const char *names[] = {"general or unknown",
                                  "time response",
                                  "auto spectrum",
                                  "cross spectrum",
                                  "frequency response function",
                                  "transmissibility",
                                  "coherence",
                                  "auto correlation",
                                  "cross correlation",
                                  "power spectral density",
                                  "energy spectral density",
                                  "probability density function",
                                  "spectrum",
                                  "cumulative frequency distribution",
                                  "peaks valley",
                                  "stress/cycles",
                                  "strain/cycles",
                                  "orbit",
                                  "mode indicator function",
                                  "force pattern",
                                  "partial power",
                                  "partial coherence",
                                  "eigenvalue",
                                  "eigenvector",
                                  "shock response spectrum",
                                  "finite impulse response filter",
                                  "multiple coherence",
                                  "order function",
                                  "phase compensation"};
    if (t >= 0 && t < static_cast<std::int64_t>(std::size(names)))
        return names[t];
    return "unknown function type";
}

const char *ordinateName(Ordinate o)
{
    switch (o) {
    case Ordinate::RealSingle:
        return "real single precision";
    case Ordinate::RealDouble:
        return "real double precision";
    case Ordinate::ComplexSingle:
        return "complex single precision";
    case Ordinate::ComplexDouble:
        return "complex double precision";
    }
    return "?";
}

std::string directionText(std::int64_t d)
{
    static const char *axes[] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    if (d == 0)
        return "scalar";
    const std::int64_t a = d < 0 ? -d : d;
    if (a > 6)
        return "dir " + std::to_string(d);
    return std::string(d < 0 ? "-" : "+") + axes[a - 1];
}

namespace {

/// Record 6: Format(2(I5,I10),2(1X,10A1,I10,I4)). Read by blanks first (entity names without
/// blanks, any alignment), then by the fixed columns (entity names with blanks).
void parseRecord6(const Source &src, const Line &l, Function &f)
{
    const std::string field = f.where() + " record 6";
    const std::vector<std::string_view> tok = splitBlanks(l.text);
    if (tok.size() == 10) {
        const std::array<int, 8> intAt{0, 1, 2, 3, 5, 6, 8, 9};
        std::array<std::int64_t, 8> v{};
        bool ok = true;
        for (std::size_t i = 0; i < intAt.size() && ok; ++i) {
            const auto x = parseInteger(tok[static_cast<std::size_t>(intAt[i])]);
            ok = x.has_value();
            if (ok)
                v[i] = *x;
        }
        if (ok) {
            f.functionType = v[0];
            f.functionId = v[1];
            f.version = v[2];
            f.loadCase = v[3];
            f.responseEntity = labelField(tok[4]);
            f.responseNode = v[4];
            f.responseDirection = v[5];
            f.referenceEntity = labelField(tok[7]);
            f.referenceNode = v[6];
            f.referenceDirection = v[7];
            return;
        }
    }
    const std::string_view t = l.text;
    const auto col = [&](std::size_t from, std::size_t width) {
        return from < t.size() ? t.substr(from, width) : std::string_view();
    };
    const std::array<std::pair<std::size_t, std::size_t>, 8> ints{
        {{0, 5}, {5, 10}, {15, 5}, {20, 10}, {41, 10}, {51, 4}, {66, 10}, {76, 4}}};
    std::array<std::int64_t, 8> v{};
    bool ok = t.size() >= 55;
    for (std::size_t i = 0; i < ints.size() && ok; ++i) {
        const std::string_view c = col(ints[i].first, ints[i].second);
        if (trim(c).empty() && i >= 6) { // reference node / direction may be left blank
            v[i] = 0;
            continue;
        }
        const auto x = parseInteger(c);
        ok = x.has_value();
        if (ok)
            v[i] = *x;
    }
    if (!ok)
        src.fail(l.number, field,
                 field +
                     ": expected function type, function id, version, load case, response "
                     "entity, node, direction, reference entity, node, direction "
                     "(Format(2(I5,I10),2(1X,10A1,I10,I4))), found '" +
                     excerpt(t) + "'");
    f.functionType = v[0];
    f.functionId = v[1];
    f.version = v[2];
    f.loadCase = v[3];
    f.responseEntity = labelField(col(31, 10));
    f.responseNode = v[4];
    f.responseDirection = v[5];
    f.referenceEntity = labelField(col(56, 10));
    f.referenceNode = v[6];
    f.referenceDirection = v[7];
}

/// The numbers of a record read by scanNumber (blank-separated or touching fields).
std::vector<double> numbersOf(const Source &src, const Line &l, const std::string &field,
                              const std::string &expected)
{
    std::vector<double> out;
    const char *p = l.text.data();
    const char *end = p + l.text.size();
    while (p < end) {
        if (isBlank(*p)) {
            ++p;
            continue;
        }
        double v = 0.0;
        bool range = false;
        const char *q = scanNumber(p, end, v, range);
        if (!q || range)
            src.fail(l.number, field,
                     field + ": expected " + expected + ", found '" + excerpt(fieldAt(p, end)) +
                         "'" + (range ? " (out of the double range)" : ""));
        out.push_back(v);
        p = q;
    }
    return out;
}

/// Record 7: Format(3I10,3E13.5).
void parseRecord7(const Source &src, const Line &l, Function &f)
{
    const std::string field = f.where() + " record 7";
    f.record7Line = l.number;
    const std::string expected =
        "ordinate data type, number of values, abscissa spacing, abscissa minimum, abscissa "
        "increment, z-axis value (Format(3I10,3E13.5))";
    const std::vector<double> v = numbersOf(src, l, field, expected);
    if (v.size() != 6)
        src.fail(l.number, field,
                 field + ": expected 6 fields: " + expected + ", found " +
                     std::to_string(v.size()));
    for (int i = 0; i < 3; ++i)
        if (v[static_cast<std::size_t>(i)] != std::floor(v[static_cast<std::size_t>(i)]) ||
            std::abs(v[static_cast<std::size_t>(i)]) > 9.0e15)
            src.fail(l.number, field,
                     field + ": field " + std::to_string(i + 1) + " must be an integer, found " +
                         numberText(v[static_cast<std::size_t>(i)]));
    const auto type = static_cast<std::int64_t>(v[0]);
    if (type != 2 && type != 4 && type != 5 && type != 6)
        src.fail(l.number, field,
                 field + ": ordinate data type " + std::to_string(type) +
                     " is not one of 2 (real single), 4 (real double), 5 (complex single), 6 "
                     "(complex double)");
    f.ordinate = static_cast<Ordinate>(type);
    f.count = static_cast<std::int64_t>(v[1]);
    if (f.count < 0)
        src.fail(l.number, field, field + ": negative number of values " + std::to_string(f.count));
    const auto spacing = static_cast<std::int64_t>(v[2]);
    if (spacing != 0 && spacing != 1)
        src.fail(l.number, field,
                 field + ": abscissa spacing " + std::to_string(spacing) +
                     " is not 0 (uneven) or 1 (even)");
    f.even = spacing == 1;
    f.abscissaMin = v[3];
    f.abscissaIncrement = v[4];
    f.zValue = v[5];
    if (f.even && f.count > 1 && !(f.abscissaIncrement > 0.0))
        src.fail(l.number, field,
                 field + ": even abscissa spacing needs an abscissa increment > 0, found " +
                     numberText(f.abscissaIncrement));
}

/// Records 8-11: Format(I10,3I5,2(1X,20A1)). Fixed columns first (labels may hold blanks),
/// else blank-separated with one-word labels.
Axis parseAxisRecord(const Source &src, const Line &l, const std::string &field)
{
    Axis a;
    const std::string_view t = l.text;
    const auto col = [&](std::size_t from, std::size_t width) {
        return from < t.size() ? t.substr(from, width) : std::string_view();
    };
    const std::array<std::pair<std::size_t, std::size_t>, 4> ints{
        {{0, 10}, {10, 5}, {15, 5}, {20, 5}}};
    std::array<std::int64_t, 4> v{};
    bool fixed = t.size() >= 25 && (t.size() == 25 || isBlank(t[25]));
    for (std::size_t i = 0; i < ints.size() && fixed; ++i) {
        const auto x = parseInteger(col(ints[i].first, ints[i].second));
        fixed = x.has_value();
        if (fixed)
            v[i] = *x;
    }
    if (fixed) {
        a.specificType = v[0];
        a.lengthExp = v[1];
        a.forceExp = v[2];
        a.temperatureExp = v[3];
        a.label = labelField(col(26, 20));
        a.unit = labelField(col(47, 20));
        return a;
    }
    const std::vector<std::string_view> tok = splitBlanks(t);
    bool ok = tok.size() >= 4 && tok.size() <= 6;
    for (std::size_t i = 0; i < 4 && ok; ++i) {
        const auto x = parseInteger(tok[i]);
        ok = x.has_value();
        if (ok)
            v[i] = *x;
    }
    if (!ok)
        src.fail(l.number, field,
                 field +
                     ": expected specific data type, length, force and temperature unit "
                     "exponents, axis label, axis units label (Format(I10,3I5,2(1X,20A1))), "
                     "found '" +
                     excerpt(t) + "'");
    a.specificType = v[0];
    a.lengthExp = v[1];
    a.forceExp = v[2];
    a.temperatureExp = v[3];
    if (tok.size() > 4)
        a.label = labelField(tok[4]);
    if (tok.size() > 5)
        a.unit = labelField(tok[5]);
    return a;
}

/// Reads up to the closing "    -1" of a dataset whose content is lines; returns them.
std::vector<Line> linesToDelimiter(const Source &src, LineReader &r, int dataset,
                                   const std::string &what, std::int64_t headerLine)
{
    std::vector<Line> lines;
    while (!r.atEnd()) {
        const Line l = r.next();
        if (isDelimiter(l.text))
            return lines;
        if (lines.size() < 16)
            lines.push_back(l);
    }
    src.fail(r.lineNumber() - 1, "dataset " + std::to_string(dataset),
             "dataset " + std::to_string(dataset) + " (" + what + ", line " +
                 std::to_string(headerLine) +
                 "): missing end-of-dataset line '    -1' (end of file reached)");
}

std::size_t binaryBytesPerSample(const Function &f, bool narrowAbscissa)
{
    const std::size_t value = f.doublePrecision() ? 8 : 4;
    const std::size_t parts = f.complex() ? 2 : 1;
    std::size_t perSample = value * parts;
    if (!f.even)
        perSample += narrowAbscissa ? 4 : value;
    return perSample;
}

/// The 58b identifier line after "58b": byte ordering, floating-point format, number of ASCII
/// lines and of bytes following.
void readBinaryIdentifier(const Source &src, const Line &header,
                          std::span<const std::string_view> headerTokens, Function &f)
{
    const std::string field = f.where() + " identifier";
    const char *expected = "byte ordering, floating-point format, number of ASCII lines, "
                           "number of bytes (Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12))";
    std::array<std::int64_t, 4> v{};
    for (std::size_t i = 0; i < 4; ++i) {
        const auto x =
            i + 1 < headerTokens.size() ? parseInteger(headerTokens[i + 1]) : std::nullopt;
        if (!x)
            src.fail(header.number, field,
                     field + ": expected " + expected + " after '58b', found '" +
                         excerpt(header.text) + "'");
        v[i] = *x;
    }
    if (v[0] != 1 && v[0] != 2)
        src.fail(header.number, field,
                 field + ": bad byte-order code " + std::to_string(v[0]) +
                     " (expected 1 = little endian or 2 = big endian)");
    f.bigEndian = v[0] == 2;
    if (v[1] != 2)
        src.fail(header.number, field,
                 field + ": floating-point format " + std::to_string(v[1]) +
                     " is not read (expected 2 = IEEE 754; 1 = DEC VMS and 3 = IBM 370 are "
                     "not supported)");
    if (v[2] != 11)
        src.fail(header.number, field,
                 field +
                     ": expected 11 ASCII lines (records 1-11) before the binary data, "
                     "the identifier declares " +
                     std::to_string(v[2]));
    if (v[3] < 0)
        src.fail(header.number, field,
                 field + ": negative number of bytes " + std::to_string(v[3]));
    f.binaryBytes = v[3];
}

/// Record 12 of a 58b dataset: the declared bytes, checked against what record 7 implies, then
/// the closing "    -1" line.
void locateBinaryData(const Source &src, LineReader &r, Function &f)
{
    const std::string field12 = f.where() + " record 12";
    const auto declared = static_cast<std::uint64_t>(f.binaryBytes);
    const std::size_t left = src.size - r.pos();
    if (declared > left)
        src.fail(f.dataLine, field12,
                 field12 + ": truncated binary data: the identifier declares " +
                     std::to_string(declared) + " bytes, the file holds " + std::to_string(left) +
                     " after line " + std::to_string(f.dataLine - 1));
    // What record 7 implies; for double uneven data both abscissa widths are accepted.
    const auto count = static_cast<std::uint64_t>(f.count);
    const std::size_t wide = binaryBytesPerSample(f, false);
    const std::size_t narrow = binaryBytesPerSample(f, true);
    const bool fitsWide = count <= declared / wide && count * wide == declared;
    const bool fitsNarrow =
        !f.even && f.doublePrecision() && count <= declared / narrow && count * narrow == declared;
    if (!fitsWide && !fitsNarrow)
        src.fail(f.dataLine, field12,
                 field12 + ": record 7 declares " + std::to_string(f.count) + " " +
                     ordinateName(f.ordinate) + (f.even ? "" : " uneven") + " values (" +
                     std::to_string(wide) + " bytes each" +
                     (!f.even && f.doublePrecision()
                          ? " or " + std::to_string(narrow) + " with a 4-byte abscissa"
                          : std::string()) +
                     "), the identifier declares " + std::to_string(declared) + " bytes");
    f.narrowAbscissa = !fitsWide && fitsNarrow;
    r.skipBytes(static_cast<std::size_t>(declared));
    f.dataEnd = r.pos();
    r.skipOneLineEnd();
    if (r.atEnd())
        src.fail(r.lineNumber(), field12,
                 f.where() + ": missing end-of-dataset line '    -1' after the " +
                     std::to_string(declared) + " bytes of binary data (end of file reached)");
    const Line l = r.next();
    if (!isDelimiter(l.text))
        src.fail(l.number, field12,
                 f.where() + ": expected the end-of-dataset line '    -1' right after the " +
                     std::to_string(declared) + " bytes of binary data, found '" + excerpt(l.text) +
                     "'");
    f.endLine = l.number;
}

void readFunction(const Source &src, LineReader &r, const Line &header, bool binary,
                  std::span<const std::string_view> headerTokens, Function &f)
{
    f.headerLine = header.number;
    f.binary = binary;
    if (binary)
        readBinaryIdentifier(src, header, headerTokens, f);
    static const char *recordNames[] = {"ID line 1",
                                        "ID line 2",
                                        "ID line 3",
                                        "ID line 4",
                                        "ID line 5",
                                        "DOF identification",
                                        "data form",
                                        "abscissa data characteristics",
                                        "ordinate (numerator) data characteristics",
                                        "ordinate denominator data characteristics",
                                        "z-axis data characteristics"};
    for (int k = 1; k <= 11; ++k) {
        const std::string field = f.where() + " record " + std::to_string(k);
        if (r.atEnd())
            src.fail(r.lineNumber() - 1, field,
                     field + ": file ends, expected record " + std::to_string(k) + " (" +
                         recordNames[k - 1] + ")");
        const Line l = r.next();
        if (isDelimiter(l.text))
            src.fail(l.number, field,
                     field + ": the dataset ends ('    -1') where record " + std::to_string(k) +
                         " (" + recordNames[k - 1] + ") was expected");
        if (k <= 5)
            f.idLines[static_cast<std::size_t>(k - 1)] = textField(l.text);
        else if (k == 6)
            parseRecord6(src, l, f);
        else if (k == 7)
            parseRecord7(src, l, f);
        else
            f.axes[static_cast<std::size_t>(k - 8)] = parseAxisRecord(src, l, field);
    }
    f.dataBegin = r.pos();
    f.dataLine = r.lineNumber();
    if (!binary) {
        const std::string field12 = f.where() + " record 12";
        // Headers only: record 12 is skipped line by line up to the delimiter; read() parses.
        while (!r.atEnd()) {
            const Line l = r.next();
            if (isDelimiter(l.text)) {
                f.dataEnd = l.begin;
                f.endLine = l.number;
                return;
            }
        }
        src.fail(r.lineNumber() - 1, field12,
                 f.where() + " (line " + std::to_string(f.headerLine) +
                     "): missing end-of-dataset line '    -1' after the data values (end of "
                     "file reached)");
    }
    locateBinaryData(src, r, f);
}

/// Dataset 151 (header): model file name, description, programs, dates.
void readHeader151(const std::vector<Line> &lines, std::vector<SourceProperty> &metadata)
{
    const auto at = [&](std::size_t i) {
        return i < lines.size() ? lines[i].text : std::string_view();
    };
    const auto add = [&](const char *key, std::string value) {
        if (!value.empty())
            metadata.push_back({key, std::move(value)});
    };
    const auto dateTime = [&](std::string_view l) {
        const std::string d = textField(l.substr(0, std::min<std::size_t>(10, l.size())));
        const std::string t = textField(l.size() > 10 ? l.substr(10, 10) : std::string_view());
        return t.empty() ? d : d + " " + t;
    };
    add("model_file_name", labelField(at(0)));
    add("model_file_description", labelField(at(1)));
    add("database_program", labelField(at(2)));
    add("database_created", dateTime(at(3)));
    add("database_saved", dateTime(at(4)));
    add("universal_file_program", labelField(at(5)));
    add("universal_file_written", dateTime(at(6)));
}

} // namespace

Scan scanFile(const Source &src)
{
    if (src.size == 0)
        src.fail(0, {}, "empty file: expected a universal file ('    -1' line, then a dataset)");
    Scan scan;
    LineReader r(src);
    std::map<std::int64_t, std::vector<int>> skipped; // dataset number -> indices
    while (true) {
        Line l;
        bool found = false;
        while (!r.atEnd()) {
            l = r.next();
            if (!trim(l.text).empty()) {
                found = true;
                break;
            }
        }
        if (!found)
            break;
        if (!isDelimiter(l.text)) {
            std::string hint;
            const std::vector<std::string_view> tok = splitBlanks(l.text);
            if (scan.datasets > 0 && tok.size() == 1 && parseInteger(tok[0]))
                hint = " (is the end-of-dataset line of dataset " + std::to_string(scan.datasets) +
                       " missing?)";
            src.fail(l.number, "dataset " + std::to_string(scan.datasets + 1),
                     "expected '    -1' starting dataset " + std::to_string(scan.datasets + 1) +
                         ", found '" + excerpt(l.text) + "'" + hint);
        }
        const int index = ++scan.datasets;
        const std::string field = "dataset " + std::to_string(index);
        if (r.atEnd())
            src.fail(l.number, field,
                     field + ": file ends after '    -1', expected the dataset number");
        const Line header = r.next();
        const std::vector<std::string_view> tok = splitBlanks(header.text);
        std::string_view number = tok.empty() ? std::string_view() : tok[0];
        bool binary = false;
        if (!number.empty() && (number.back() == 'b' || number.back() == 'B')) {
            binary = true;
            number.remove_suffix(1);
        }
        const auto type = parseInteger(number);
        if (!type || *type < 0)
            src.fail(header.number, field,
                     field + ": expected the dataset number (I6) after '    -1', found '" +
                         excerpt(header.text) + "'");
        if (*type == 58) {
            Function f;
            f.dataset = index;
            readFunction(src, r, header, binary, tok, f);
            scan.functions.push_back(std::move(f));
            continue;
        }
        const std::string what = std::to_string(*type) + (binary ? "b" : "");
        if (binary) {
            // A foreign binary dataset: the identifier line has the 58b layout.
            std::array<std::int64_t, 4> v{};
            for (std::size_t i = 0; i < 4; ++i) {
                const auto x = i + 1 < tok.size() ? parseInteger(tok[i + 1]) : std::nullopt;
                if (!x || *x < 0)
                    src.fail(header.number, field,
                             field + " (" + what +
                                 "): expected byte ordering, floating-point format, number of "
                                 "ASCII lines and number of bytes after '" +
                                 what + "', found '" + excerpt(header.text) + "'");
                v[i] = *x;
            }
            for (std::int64_t k = 0; k < v[2]; ++k) {
                if (r.atEnd())
                    src.fail(r.lineNumber() - 1, field,
                             field + " (" + what + "): file ends in its " + std::to_string(v[2]) +
                                 " ASCII lines");
                r.next();
            }
            const auto bytes = static_cast<std::uint64_t>(v[3]);
            if (bytes > src.size - r.pos())
                src.fail(
                    r.lineNumber(), field,
                    field + " (" + what + "): truncated binary data: " + std::to_string(bytes) +
                        " bytes declared, " + std::to_string(src.size - r.pos()) + " in the file");
            r.skipBytes(static_cast<std::size_t>(bytes));
            r.skipOneLineEnd();
            const Line end = r.atEnd() ? Line{} : r.next();
            if (!isDelimiter(end.text))
                src.fail(end.number > 0 ? end.number : r.lineNumber(), field,
                         field + " (" + what +
                             "): expected the end-of-dataset line '    -1' after its binary "
                             "data");
            skipped[*type].push_back(index);
            continue;
        }
        const std::vector<Line> lines = linesToDelimiter(src, r, index, what, header.number);
        if (*type == 151)
            readHeader151(lines, scan.metadata);
        else
            skipped[*type].push_back(index);
    }
    if (scan.datasets == 0)
        src.fail(0, {}, "no dataset found: expected '    -1' lines delimiting datasets");
    for (const auto &[type, indices] : skipped) {
        std::string list;
        for (std::size_t i = 0; i < indices.size() && i < 10; ++i)
            list += (i ? ", " : "") + std::to_string(indices[i]);
        if (indices.size() > 10)
            list += ", ...";
        scan.warnings.push_back("skipped " + std::to_string(indices.size()) + " dataset" +
                                (indices.size() > 1 ? "s" : "") + " " + std::to_string(type) +
                                " (dataset " + list +
                                "): only dataset 58 / 58b (function at nodal DOF) holds channels");
    }
    return scan;
}

} // namespace torsion::core::uff58
