#pragma once
// Which files the window opens, built from the reader registry (core::ReaderRegistry): the
// open and import dialogs' filters, drag and drop acceptance and the recent-files menu ask
// here, and no run-file suffix list exists anywhere else in the application.

#include <QString>

namespace torsion::app {

/// File-dialog filter string: with `withCampaigns`, "Campaigns and runs (*.json <every run
/// pattern>)" and "Campaign files (*.json)" first; then "All run files (<every pattern>)", one
/// entry per registered reader ("NI TDMS (*.tdms)"), and "All files (*)".
[[nodiscard]] QString runFileDialogFilter(bool withCampaigns);

/// True for a campaign file name (.json, any case).
[[nodiscard]] bool isCampaignFileName(const QString &path);

/// True for a campaign file or a file whose extension a registered reader claims (drops,
/// recent files). The file need not exist.
[[nodiscard]] bool isOpenableFileName(const QString &path);

} // namespace torsion::app
