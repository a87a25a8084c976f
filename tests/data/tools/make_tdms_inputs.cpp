// Writes the hostile TDMS inputs of tests/data/bad/ (manifest expected-tdms.json) with the test
// writer tests/common/TdmsTestWriter.h. Run once; the small outputs are committed:
//   cmake --build build/dev --target make_tdms_inputs
//   ./build/dev/tests/make_tdms_inputs tests/data/bad fuzz/corpus/tdms
// The optional second directory receives valid seed files of the fuzz target fuzz_tdms.
#include <TdmsTestWriter.h>

#include <cstdio>

namespace tw = torsion::test::tdms;

namespace {

/// Segment 1 of every file: channel "speed" (f64, 2 values per chunk) in group "g".
tw::Segment first()
{
    tw::Segment s;
    s.objects = {tw::noData(tw::path({}), {tw::Property::str("name", "hostile")}),
                 tw::noData(tw::path({"g"})), tw::plain(tw::path({"g", "speed"}), tw::F64, 2)};
    s.raw = tw::Bytes().put(1.0).put(2.0).data();
    return s;
}

tw::Segment more(double a, double b)
{
    tw::Segment s;
    s.toc = tw::RawData;
    s.raw = tw::Bytes().put(a).put(b).put(a + 10).put(b + 10).data(); // 2 chunks
    return s;
}

bool write(const char *dir, const char *name, const std::vector<std::uint8_t> &bytes)
{
    const QString p = QString::fromLocal8Bit(dir) + "/" + QString::fromLatin1(name);
    if (!tw::writeFile(p, bytes)) {
        std::fprintf(stderr, "cannot write %s\n", qPrintable(p));
        return false;
    }
    return true;
}

/// Valid files exercising each feature: the fuzzer's starting points.
bool writeSeeds(const char *dir)
{
    bool ok = true;
    ok &= write(dir, "reuse.tdms", tw::fileBytes({first(), more(3, 4), more(5, 6)}));
    {
        tw::Segment s;
        s.toc = tw::MetaData | tw::NewObjList | tw::RawData | tw::Interleaved | tw::BigEndian;
        s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "a"}), tw::I16, 2),
                     tw::plain(tw::path({"g", "b"}), tw::F32, 2,
                               {tw::Property::f64("wf_increment", 0.001),
                                tw::Property::str("unit_string", "rpm")})};
        s.raw = tw::Bytes(true)
                    .put(std::int16_t{1})
                    .put(1.5f)
                    .put(std::int16_t{2})
                    .put(2.5f)
                    .put(std::int16_t{3})
                    .put(3.5f)
                    .put(std::int16_t{4})
                    .put(4.5f)
                    .data();
        ok &= write(dir, "interleaved_be.tdms", tw::fileBytes({s}));
    }
    {
        tw::Segment s;
        s.objects = {tw::noData(tw::path({}), {tw::Property::time("start", {3786912000, 1})}),
                     tw::plain(tw::path({"g", "t"}), tw::Time, 2),
                     tw::plain(tw::path({"g", "n"}), tw::String, 1)};
        s.objects[2].stringBytes = 7;
        s.raw = tw::Bytes()
                    .time({3786912000, 0})
                    .time({3786912001, 5})
                    .put(std::uint32_t{3})
                    .put(std::uint8_t{'a'})
                    .put(std::uint8_t{'b'})
                    .put(std::uint8_t{'c'})
                    .data();
        ok &= write(dir, "timestamp_string.tdms", tw::fileBytes({s}));
    }
    {
        tw::Object lin;
        lin.path = tw::path({"dev", "lin"});
        lin.index = tw::Object::Index::Daqmx;
        lin.count = 2;
        lin.scalers = {{tw::DI16, 0, 0, 0, 0}};
        lin.widths = {4};
        lin.properties = {tw::Property::u32("NI_Number_Of_Scales", 2),
                          tw::Property::str("NI_Scale[1]_Scale_Type", "Linear"),
                          tw::Property::f64("NI_Scale[1]_Linear_Slope", 0.5),
                          tw::Property::f64("NI_Scale[1]_Linear_Y_Intercept", 1.0),
                          tw::Property::u32("NI_Scale[1]_Linear_Input_Source", 0)};
        tw::Object dig = lin;
        dig.path = tw::path({"dev", "line3"});
        dig.index = tw::Object::Index::DaqmxDigital;
        dig.scalers = {{tw::DU8, 0, 19, 0, 0}};
        dig.properties = {};
        tw::Segment s;
        s.toc = tw::MetaData | tw::NewObjList | tw::RawData | tw::DaqmxRawData;
        s.objects = {tw::noData(tw::path({})), lin, dig};
        s.raw = tw::Bytes()
                    .put(std::int16_t{10})
                    .put(std::uint16_t{0x0800})
                    .put(std::int16_t{-10})
                    .put(std::uint16_t{0})
                    .data();
        ok &= write(dir, "daqmx.tdms", tw::fileBytes({s}));
    }
    return ok;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: make_tdms_inputs <tests/data/bad> [<fuzz seed dir>]\n");
        return 2;
    }
    const char *dir = argv[1];
    bool ok = true;

    // A recording cut off inside segment 3: its first chunk (2 values) is intact, the second
    // has 5 of 16 bytes.
    {
        std::vector<std::uint8_t> b = tw::fileBytes({first(), more(3, 4), more(5, 6)});
        b.resize(b.size() - 16 + 5);
        ok &= write(dir, "tdms_truncated_segment.tdms", b);
    }
    // The writer never closed the file: next-segment offset 0xFFFFFFFFFFFFFFFF in segment 2.
    {
        tw::Segment s = more(3, 4);
        s.nextOffset = 0xFFFFFFFFFFFFFFFFull;
        ok &= write(dir, "tdms_open_ended.tdms", tw::fileBytes({first(), s}));
    }
    // Lead-in of segment 2 says its metadata is 1 MiB long; the file is a few hundred bytes.
    {
        tw::Segment s = more(3, 4);
        s.rawOffset = 1u << 20;
        s.nextOffset = (1u << 20) + 32;
        ok &= write(dir, "tdms_leadin_offset_past_end.tdms", tw::fileBytes({first(), s}));
    }
    // Segment 2's tag is not "TDSm" (the first segment's next-segment offset points at junk).
    {
        std::vector<std::uint8_t> b = tw::fileBytes({first(), more(3, 4)});
        const std::size_t second = tw::fileBytes({first()}).size();
        b[second] = 'X';
        ok &= write(dir, "tdms_bad_tag_segment2.tdms", b);
    }
    // A raw data index with data type code 0x77 (no tdsDataType).
    {
        tw::Segment s = first();
        s.objects[2].type = 0x77;
        ok &= write(dir, "tdms_unknown_type_code.tdms", tw::fileBytes({s}));
    }
    // 17 bytes of raw data for an index of 2 f64 values (16-byte chunks).
    {
        tw::Segment s = first();
        s.raw.push_back(0);
        ok &= write(dir, "tdms_raw_size_mismatch.tdms", tw::fileBytes({s}));
    }
    // A channel whose scaling is a thermocouple scale: not supported, must not come out raw.
    {
        tw::Segment s = first();
        s.objects[2].properties = {tw::Property::str("NI_Scaling_Status", "unscaled"),
                                   tw::Property::u32("NI_Number_Of_Scales", 1),
                                   tw::Property::str("NI_Scale[0]_Scale_Type", "Thermocouple")};
        ok &= write(dir, "tdms_unsupported_scale.tdms", tw::fileBytes({s}));
    }
    if (argc == 3)
        ok &= writeSeeds(argv[2]);
    return ok ? 0 : 1;
}
