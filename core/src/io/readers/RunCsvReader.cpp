// Run CSV v1 behind the registry: TorsionBench's own text format, native (no profile needed).
#include "NativeRunChannels.h"

#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunReader.h>

#include <cstring>

namespace torsion::core {

namespace {

class RunCsvReader final : public RunReader
{
public:
    std::string name() const override { return "run-csv"; }
    std::string displayName() const override { return "TorsionBench run CSV v1"; }
    std::vector<std::string> extensions() const override { return {"csv"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        std::string_view text(reinterpret_cast<const char *>(head.data()), head.size());
        if (text.substr(0, 3) == "\xEF\xBB\xBF")
            text.remove_prefix(3);
        if (text.substr(0, 19) == "# torsionbench-run:")
            return 100;
        // Without the signature line: the header row of either layout, after `# key: value`.
        std::size_t pos = 0;
        while (pos < text.size() && text[pos] == '#') {
            const std::size_t nl = text.find('\n', pos);
            if (nl == std::string_view::npos)
                return 0;
            pos = nl + 1;
        }
        const std::string_view rest = text.substr(pos);
        if (rest.substr(0, 14) == "channel,edge_s" || rest.substr(0, 7) == "time_s,")
            return 90;
        const bool csv = fileName.size() > 4 && (fileName.substr(fileName.size() - 4) == ".csv" ||
                                                 fileName.substr(fileName.size() - 4) == ".CSV");
        // Another CSV: the delimited-text reader claims it with more confidence.
        return csv ? 10 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        return detail::catalogueOfRun(readRunCsv(path), name());
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        return detail::channelDataOfRun(readRunCsv(path), ids);
    }

    bool isNative() const override { return true; }
    Run readNative(const QString &path) const override { return readRunCsv(path); }
};

} // namespace

std::unique_ptr<RunReader> makeRunCsvReader()
{
    return std::make_unique<RunCsvReader>();
}

} // namespace torsion::core
