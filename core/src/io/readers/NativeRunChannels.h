#pragma once
// The channel catalogue of a native run (run CSV v1, TorsionBench MAT): what `inspect` lists and
// what an import profile can map when a native file is imported anyway.
// Ids: `time_s`, `<channel>_<unit>` for sampled channels (the CSV column), `<channel>_edge_s`
// for pulse channels.

#include <torsion/core/io/Run.h>
#include <torsion/core/io/SourceChannels.h>

#include <span>
#include <string>
#include <vector>

namespace torsion::core::detail {

[[nodiscard]] ChannelCatalogue catalogueOfRun(const Run &run, const std::string &reader);
/// The data of the named channels (all when `ids` is empty). InputError for an unknown id.
[[nodiscard]] std::vector<ChannelData> channelDataOfRun(const Run &run,
                                                        std::span<const std::string> ids);

} // namespace torsion::core::detail
