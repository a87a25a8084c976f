#include "RunCache.h"

#include <torsion/core/io/ImportProfile.h>

#include <utility>

namespace torsion::app {

RunSource RunCache::sourceOf(const QString &campaignPath, const core::CampaignRun &entry)
{
    RunSource source;
    source.path = core::resolveRunPath(campaignPath, entry);
    if (entry.profile) {
        source.profile = entry.profile;
    } else if (!entry.profilePath.empty()) {
        source.profilePath = core::resolveProfilePath(campaignPath, entry);
        source.profile = core::loadImportProfile(source.profilePath);
    }
    return source;
}

std::function<std::shared_ptr<const core::Run>(const core::CampaignRun &, const QString &)>
RunCache::campaignLoader(std::shared_ptr<RunCache> cache, QString campaignPath,
                         std::stop_token stop)
{
    return [cache = std::move(cache), campaignPath = std::move(campaignPath),
            stop](const core::CampaignRun &entry, const QString &) {
        return cache->load(sourceOf(campaignPath, entry), stop).run;
    };
}

std::string RunCache::keyOf(const RunSource &source)
{
    std::string key = source.path.toStdString();
    key += '\n';
    if (source.profile)
        key += core::formatImportProfile(*source.profile).toStdString();
    else
        key += source.profilePath.toStdString();
    return key;
}

LoadedRun RunCache::load(const RunSource &source, std::stop_token stop)
{
    const std::string key = keyOf(source);
    std::promise<LoadedRun> promise;
    int generation = 0;
    {
        std::unique_lock lock(m_mutex);
        if (const auto it = m_runs.find(key); it != m_runs.end())
            return it->second;
        if (const auto it = m_reading.find(key); it != m_reading.end()) {
            Pending pending = it->second;
            lock.unlock();
            return pending.get(); // rethrows the reader's error
        }
        if (stop.stop_requested())
            throw core::AnalysisCancelled();
        m_reading.emplace(key, promise.get_future().share());
        generation = m_generation;
    }
    LoadedRun loaded;
    try {
        core::ImportedRun imported =
            core::loadRunFile(source.path, source.profile ? &*source.profile : nullptr);
        loaded.run = std::make_shared<const core::Run>(std::move(imported.run));
        loaded.warnings = std::move(imported.warnings);
    } catch (...) {
        promise.set_exception(std::current_exception());
        const std::lock_guard lock(m_mutex);
        m_reading.erase(key);
        ++m_reads;
        throw;
    }
    promise.set_value(loaded);
    std::function<void(const std::string &)> notify;
    {
        const std::lock_guard lock(m_mutex);
        m_reading.erase(key);
        ++m_reads;
        if (generation == m_generation) {
            m_runs[key] = loaded;
            notify = m_onRead;
        }
    }
    if (notify)
        notify(key);
    return loaded;
}

std::shared_ptr<const core::Run> RunCache::find(const RunSource &source) const
{
    const std::lock_guard lock(m_mutex);
    const auto it = m_runs.find(keyOf(source));
    return it == m_runs.end() ? nullptr : it->second.run;
}

void RunCache::insert(const RunSource &source, std::shared_ptr<const core::Run> run,
                      std::vector<std::string> warnings)
{
    if (!run)
        return;
    const std::lock_guard lock(m_mutex);
    m_runs[keyOf(source)] = LoadedRun{std::move(run), std::move(warnings)};
}

std::shared_ptr<const core::RunMetadata> RunCache::metadata(const RunSource &source) const
{
    const std::string key = keyOf(source);
    const std::lock_guard lock(m_mutex);
    if (const auto it = m_runs.find(key); it != m_runs.end())
        return {it->second.run, &it->second.run->metadata};
    const auto it = m_metadata.find(key);
    return it == m_metadata.end() ? nullptr : it->second;
}

void RunCache::keepMetadata(const RunSource &source, core::RunMetadata metadata)
{
    const std::string key = keyOf(source);
    std::function<void(const std::string &)> notify;
    {
        const std::lock_guard lock(m_mutex);
        m_metadata[key] = std::make_shared<const core::RunMetadata>(std::move(metadata));
        notify = m_onRead;
    }
    if (notify)
        notify(key);
}

std::shared_ptr<const core::RunResult> RunCache::result(const RunSource &source) const
{
    const std::lock_guard lock(m_mutex);
    const auto it = m_results.find(keyOf(source));
    return it == m_results.end() ? nullptr : it->second;
}

void RunCache::keepResult(const RunSource &source, std::shared_ptr<const core::RunResult> result)
{
    const std::lock_guard lock(m_mutex);
    m_results[keyOf(source)] = std::move(result);
}

void RunCache::dropResults()
{
    const std::lock_guard lock(m_mutex);
    m_results.clear();
}

void RunCache::clear()
{
    const std::lock_guard lock(m_mutex);
    m_runs.clear();
    m_results.clear();
    m_metadata.clear();
    ++m_generation;
}

int RunCache::reads() const
{
    const std::lock_guard lock(m_mutex);
    return m_reads;
}

void RunCache::setReadCallback(std::function<void(const std::string &key)> callback)
{
    const std::lock_guard lock(m_mutex);
    m_onRead = std::move(callback);
}

} // namespace torsion::app
