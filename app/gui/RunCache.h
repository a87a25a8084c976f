#pragma once

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Run.h>

#include <QString>

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace torsion::app {

/// Where a run's data come from: its resolved file and its import profile (nullopt = a native
/// file, or a foreign one through its complete suggested profile).
struct RunSource
{
    QString path;
    std::optional<core::ImportProfile> profile;
    /// The profile file the entry names (part of the key: an edited profile file is another run).
    QString profilePath;
};

/// A run as read from its file, with the reader's warnings.
struct LoadedRun
{
    std::shared_ptr<const core::Run> run;
    std::vector<std::string> warnings;
};

/// The campaign document's store of run data: every run is read from its file once (by
/// core::loadRunFile) and shared by every view, the campaign analysis and the export. Keyed by
/// the resolved path plus the import profile (keyOf()). It also keeps the RunResult of runs the
/// views analysed on their own, so that each is analysed once.
///
/// Thread-safe: load() runs on the caller's thread (a BackgroundTask or a campaign-analysis
/// worker, never the GUI thread); two callers asking for the same run share one read.
class RunCache final
{
public:
    /// The source of campaign entry `entry` of the campaign file `campaignPath` (path and
    /// profile file resolved against its folder, the profile file read). Throws
    /// core::InputError when the profile file cannot be read.
    [[nodiscard]] static RunSource sourceOf(const QString &campaignPath,
                                            const core::CampaignRun &entry);
    /// A CampaignAnalysisControl::loadRun that reads through `cache` (runs of the campaign file
    /// `campaignPath`); stops with `stop`.
    [[nodiscard]] static std::function<std::shared_ptr<const core::Run>(const core::CampaignRun &,
                                                                        const QString &)>
    campaignLoader(std::shared_ptr<RunCache> cache, QString campaignPath, std::stop_token stop);

    /// Cache key of `source`: resolved path, then the profile (inline JSON or its file).
    [[nodiscard]] static std::string keyOf(const RunSource &source);

    /// The run of `source`: from the cache, else read now on the calling thread (a concurrent
    /// caller for the same key waits for that read instead of reading again). Throws what
    /// core::loadRunFile throws (a failed read is not kept, the next call tries again) and
    /// core::AnalysisCancelled when `stop` was requested before the read.
    [[nodiscard]] LoadedRun load(const RunSource &source, std::stop_token stop = {});
    /// The run of `source` when it is in the cache (never reads; null while being read).
    [[nodiscard]] std::shared_ptr<const core::Run> find(const RunSource &source) const;
    /// Keeps `run`, already read elsewhere (the import dialog), as the data of `source`.
    void insert(const RunSource &source, std::shared_ptr<const core::Run> run,
                std::vector<std::string> warnings = {});

    /// The metadata of the run of `source`: that of the run in the cache, else what
    /// keepMetadata() kept of it; null when neither has it.
    [[nodiscard]] std::shared_ptr<const core::RunMetadata> metadata(const RunSource &source) const;
    /// Keeps the metadata of the run of `source`, analysed from its file without being loaded
    /// whole (a long pulse recording the views streamed); calls the read callback as a read
    /// does.
    void keepMetadata(const RunSource &source, core::RunMetadata metadata);

    /// The analysis of a run the views had analysed on their own (a run file opened alone, an
    /// excluded run), kept by keepResult(); null when none.
    [[nodiscard]] std::shared_ptr<const core::RunResult> result(const RunSource &source) const;
    void keepResult(const RunSource &source, std::shared_ptr<const core::RunResult> result);
    /// Forgets the kept analyses (the settings they were made with changed); the data stay.
    void dropResults();
    /// Forgets everything (another campaign was opened). Reads in progress finish unkept.
    void clear();

    /// How many times a file was read (tests count loads through the cache).
    [[nodiscard]] int reads() const;

    /// Called (on the reading thread) after a run was read and kept, or its metadata kept, with
    /// its key.
    void setReadCallback(std::function<void(const std::string &key)> callback);

private:
    using Pending = std::shared_future<LoadedRun>;

    mutable std::mutex m_mutex;
    std::map<std::string, LoadedRun> m_runs;
    std::map<std::string, Pending> m_reading;
    std::map<std::string, std::shared_ptr<const core::RunResult>> m_results;
    std::map<std::string, std::shared_ptr<const core::RunMetadata>> m_metadata; ///< streamed
    int m_reads = 0;
    int m_generation = 0; ///< bumped by clear(): reads started before are not kept
    std::function<void(const std::string &)> m_onRead;
};

} // namespace torsion::app
