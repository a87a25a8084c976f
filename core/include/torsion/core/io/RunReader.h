#pragma once
// The reader registry: one small class per file format, registered once. loadRun(), the CLI's
// `inspect` / `import`, the GUI's open-dialog filters, drag and drop and recent files all ask the
// registry; no list of file suffixes exists anywhere else.

#include <torsion/core/io/Run.h>
#include <torsion/core/io/SourceChannels.h>

#include <QString>

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// Format-specific reader settings from an import profile ("reader_options"), key -> text.
using ReaderOptions = std::vector<SourceProperty>;

/// The value of `key` in `options`, nullopt when absent.
[[nodiscard]] std::optional<std::string> readerOption(const ReaderOptions &options,
                                                      std::string_view key);

/// The first values, last value and mean of one channel (RunReader::preview()).
struct ChannelPreview
{
    std::string id;
    std::vector<double> first;  ///< up to the requested count, file units
    std::optional<double> last; ///< nullopt when not read
    std::optional<double> mean; ///< nullopt when not computed (channel too large to read whole)
};

/// The mean a preview shows of `values` (not empty, all finite): their plain sum over their
/// count, and where that sum overflows (values near the double range: 1e308 + 1e308) the sum of
/// each value over the count; it lies within the values' range, so it is finite.
[[nodiscard]] double previewMean(std::span<const double> values);

/// How many leading bytes of a file sniff() gets (fewer when the file is shorter).
inline constexpr std::size_t kSniffBytes = 4096;

/// One file format. Implementations are stateless and thread-safe (every call opens the file).
class RunReader
{
public:
    virtual ~RunReader() = default;

    /// Registry key, lower case, stable (profiles and `inspect --json` name it): "run-csv",
    /// "mat", "delimited", "uff58", "tdms", "audio", "hdf5".
    [[nodiscard]] virtual std::string name() const = 0;
    /// Human-readable format name for dialogs ("NI TDMS").
    [[nodiscard]] virtual std::string displayName() const = 0;
    /// File name extensions without the dot, lower case ({"tdms"}).
    [[nodiscard]] virtual std::vector<std::string> extensions() const = 0;

    /// Confidence 0..100 that `head` (the first kSniffBytes bytes) starts a file of this format:
    /// 100 = a magic number matched, 50-90 = the structure looks right, 10-40 = only the
    /// extension of `fileName` fits, 0 = not this format. Never throws.
    [[nodiscard]] virtual int sniff(std::span<const std::byte> head,
                                    std::string_view fileName) const = 0;

    /// Lists the channels from the file's headers without reading bulk data. InputError naming
    /// the file and the record / segment / line on a malformed file.
    /// `options` are the profile's `reader_options` (e.g. delimited text: "delimiter",
    /// "decimal", "header_line", "units_line"); a reader ignores keys it does not know, and
    /// throws InputError for a known key with a bad value.
    [[nodiscard]] virtual ChannelCatalogue listChannels(const QString &path,
                                                        const ReaderOptions &options) const = 0;

    /// Reads the channels whose ids are given (all when `ids` is empty), in that order, in the
    /// file's units. InputError on a malformed file or an unknown id.
    [[nodiscard]] virtual std::vector<ChannelData> read(const QString &path,
                                                        std::span<const std::string> ids,
                                                        const ReaderOptions &options) const = 0;

    /// A quick look at channels for `inspect` and the import dialog: the first `firstCount`
    /// values, the last value and the mean of each channel in `catalogue` (in catalogue order).
    /// The mean (and, for formats that cannot seek, the last value) is computed only when the
    /// channel data are at most `fullReadLimit_bytes` in the file; otherwise it stays nullopt
    /// and the caller says so. The default reads whole channels through read() when the file is
    /// small enough and only lists otherwise; formats that can seek override it to stay fast on
    /// large files (reading the first values and the last one directly).
    [[nodiscard]] virtual std::vector<ChannelPreview>
    preview(const QString &path, const ChannelCatalogue &catalogue, const ReaderOptions &options,
            std::size_t firstCount, std::int64_t fullReadLimit_bytes) const;

    /// True for TorsionBench's own formats (run CSV v1, MAT with the run variable names), whose
    /// files load into a Run without a profile through readNative().
    [[nodiscard]] virtual bool isNative() const { return false; }
    /// Loads a run of a native format; only called when isNative() (and, for MAT, when the file
    /// holds TorsionBench's variable names: nativeApplies()).
    [[nodiscard]] virtual Run readNative(const QString &path) const;
    /// For a format that holds both native and foreign files (MAT): whether this file is native.
    [[nodiscard]] virtual bool nativeApplies(const QString & /*path*/) const { return isNative(); }
};

/// A file-dialog filter entry built from the registry.
struct FileFilter
{
    std::string displayName;           ///< "NI TDMS"
    std::vector<std::string> patterns; ///< {"*.tdms"}
};

/// The registered readers, in a fixed order. Thread-safe (built once, immutable).
class ReaderRegistry
{
public:
    [[nodiscard]] static const ReaderRegistry &instance();

    [[nodiscard]] const std::vector<std::unique_ptr<RunReader>> &readers() const
    {
        return m_readers;
    }
    /// The reader registered under `name`, nullptr when none.
    [[nodiscard]] const RunReader *find(std::string_view name) const;
    /// The reader with the highest sniff() confidence for the file (its first kSniffBytes bytes
    /// and its name). InputError naming the file when it cannot be opened or no reader claims it
    /// (confidence 0 from all).
    [[nodiscard]] const RunReader &detect(const QString &path) const;
    /// Every extension of every reader, lower case, without dot, no duplicates.
    [[nodiscard]] std::vector<std::string> allExtensions() const;
    /// One filter per reader plus, first, "All supported files" with every pattern.
    [[nodiscard]] std::vector<FileFilter> fileFilters() const;
    /// True when `fileName`'s extension belongs to some reader (drag and drop acceptance).
    [[nodiscard]] bool hasKnownExtension(std::string_view fileName) const;

private:
    ReaderRegistry();
    std::vector<std::unique_ptr<RunReader>> m_readers;
};

// Factories of the built-in readers (each in its own source file under core/src/io/readers/).
[[nodiscard]] std::unique_ptr<RunReader> makeRunCsvReader();
[[nodiscard]] std::unique_ptr<RunReader> makeMatReader();
[[nodiscard]] std::unique_ptr<RunReader> makeDelimitedTextReader();
[[nodiscard]] std::unique_ptr<RunReader> makeUff58Reader();
[[nodiscard]] std::unique_ptr<RunReader> makeTdmsReader();
[[nodiscard]] std::unique_ptr<RunReader> makeAudioReader();
[[nodiscard]] std::unique_ptr<RunReader> makeHdf5Reader();

} // namespace torsion::core
