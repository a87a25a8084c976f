#pragma once
// Internal: the JSON form of the campaign's figures (campaignResultToJson).

#include <torsion/core/campaign/CampaignAnalysis.h>

#include <QJsonObject>

#include <vector>

namespace torsion::core::detail {

/// {<spec id>: [curves or points]} with the keys `campaign --json` has always used.
[[nodiscard]] QJsonObject figuresToJson(const std::vector<FigureData> &figures);

} // namespace torsion::core::detail
