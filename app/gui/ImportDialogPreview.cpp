// ImportDialog: the preview of the selected channels, read off the GUI thread.

#include "ImportDialog.h"
#include "ImportDialogSupport.h"

#include "BackgroundTask.h"
#include "Settings.h"
#include "SourceChannelModel.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/ViewStyle.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QwtLegend>
#include <QwtPlot>
#include <QwtPlotCanvas>
#include <QwtPlotGrid>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace torsion::app {

using namespace importdialog;

// --- preview ----------------------------------------------------------------------------------

void ImportDialog::selectPreviewRows()
{
    m_filling = true;
    QItemSelection selection;
    for (const std::string &id : m_previewIds) {
        const int row = m_channels->rowOf(id);
        if (row >= 0)
            selection.select(m_channels->index(row, 0),
                             m_channels->index(row, SourceChannelModel::ColumnCount - 1));
    }
    m_channelView->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    m_filling = false;
}

void ImportDialog::setPreviewChannels(const std::vector<std::string> &ids)
{
    m_previewIds.clear();
    for (const std::string &id : ids)
        if (catalogue().find(id) && m_previewIds.size() < kMaxPreviewChannels &&
            std::find(m_previewIds.begin(), m_previewIds.end(), id) == m_previewIds.end())
            m_previewIds.push_back(catalogue().find(id)->id);

    // Read what is not cached yet, with the time channels they are sampled against.
    std::vector<std::string> missing;
    std::set<std::string> times;
    for (const std::string &id : m_previewIds) {
        if (m_previewCache.count(id))
            continue;
        missing.push_back(id);
        const core::SourceChannel *c = catalogue().find(id);
        if (!c->dt_s && !c->hasOwnAbscissa && !c->timeChannel.empty() &&
            catalogue().find(c->timeChannel))
            times.insert(catalogue().find(c->timeChannel)->id);
    }
    if (missing.empty()) {
        rebuildCurves();
        return;
    }
    m_previewStatus->setText(tr("Reading the channels for the preview..."));
    m_previewStatus->setVisible(true);
    std::vector<std::string> toRead = missing;
    for (const std::string &t : times)
        if (std::find(toRead.begin(), toRead.end(), t) == toRead.end())
            toRead.push_back(t);
    const QString path = m_path;
    const core::RunReader *reader = m_reader;
    const core::ReaderOptions options = m_options;
    const core::ChannelCatalogue cat = catalogue();
    m_previewTask->start([path, reader, options, cat, toRead,
                          missing](std::stop_token stop, const BackgroundTask::Progress &) {
        const std::vector<core::ChannelData> channels = reader->read(path, toRead, options);
        if (stop.stop_requested())
            return std::any();
        std::map<std::string, const core::ChannelData *> byId;
        for (const core::ChannelData &d : channels)
            byId[d.id] = &d;
        auto out = std::make_shared<std::map<std::string, PreviewSeries>>();
        for (const std::string &id : missing) {
            const auto it = byId.find(id);
            if (it == byId.end())
                continue;
            const core::ChannelData &d = *it->second;
            const core::SourceChannel *c = cat.find(id);
            auto x = std::make_shared<std::vector<double>>();
            PreviewSeries s;
            if (!d.abscissa_s.empty() && d.abscissa_s.size() == d.values.size()) {
                *x = d.abscissa_s;
            } else if (d.dt_s || (c && c->dt_s)) {
                const double dt = d.dt_s ? *d.dt_s : *c->dt_s;
                const double t0 = d.dt_s ? d.start_s : c->start_s;
                x->resize(d.values.size());
                for (size_t i = 0; i < x->size(); ++i)
                    (*x)[i] = t0 + dt * double(i);
            } else if (const core::SourceChannel *tc =
                           c && !c->timeChannel.empty() ? cat.find(c->timeChannel) : nullptr;
                       tc && byId.count(tc->id) &&
                       byId.at(tc->id)->values.size() == d.values.size()) {
                // Time channels in ms or us are drawn in seconds; an unknown unit as written.
                const std::optional<core::UnitInfo> unit = core::findUnit(
                    tc->unit.empty() ? std::string("s") : tc->unit, core::Dimension::Time);
                const double factor = unit ? unit->factor : 1.0;
                const std::vector<double> &t = byId.at(tc->id)->values;
                x->resize(t.size());
                for (size_t i = 0; i < t.size(); ++i)
                    (*x)[i] = t[i] * factor;
            } else {
                x->resize(d.values.size());
                for (size_t i = 0; i < x->size(); ++i)
                    (*x)[i] = double(i);
                s.timeAxis = false;
            }
            s.x = std::move(x);
            s.y = std::make_shared<const std::vector<double>>(d.values);
            (*out)[id] = std::move(s);
        }
        return std::any(
            std::shared_ptr<const std::map<std::string, PreviewSeries>>(std::move(out)));
    });
}

void ImportDialog::rebuildCurves()
{
    for (QwtPlotCurve *c : m_curves) {
        c->detach();
        delete c;
    }
    m_curves.clear();
    m_curveIds.clear();
    bool allTime = true;
    bool anyTime = false;
    int colour = 0;
    // The first channel's unit owns the left axis; channels in other units (a speed in rpm
    // beside angles in deg) go to the right one, so that neither is flattened by the other.
    std::optional<QString> leftUnit;
    QStringList rightUnits;
    for (const std::string &id : m_previewIds) {
        const auto it = m_previewCache.find(id);
        if (it == m_previewCache.end())
            continue;
        const core::SourceChannel *c = catalogue().find(id);
        const QString unit = c ? qs(c->unit) : QString();
        if (!leftUnit)
            leftUnit = unit;
        const bool right = unit != *leftUnit;
        if (right && !rightUnits.contains(unit))
            rightUnits.push_back(unit);
        auto *curve = new widgets::LevelOfDetailCurve(c ? channelLabel(*c) : qs(id));
        curve->setPen(widgets::style::seriesColour(colour++), 1.0);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
        curve->setData(new widgets::LevelOfDetailSeries(it->second.x, it->second.y));
        curve->setYAxis(right ? QwtAxis::YRight : QwtAxis::YLeft);
        // Channels without a time (edge lists, counter values) are drawn against their sample
        // index on the top axis, so that they do not squeeze the sampled ones into a corner.
        curve->setXAxis(it->second.timeAxis ? QwtAxis::XBottom : QwtAxis::XTop);
        curve->attach(m_plot);
        m_curves.push_back(curve);
        m_curveIds.push_back(id);
        allTime = allTime && it->second.timeAxis;
        anyTime = anyTime || it->second.timeAxis;
    }
    const auto axisTitle = [](const QStringList &units) {
        QStringList shown;
        for (const QString &u : units)
            shown.push_back(u.isEmpty() ? tr("no unit") : u);
        return shown.isEmpty() ? tr("Value [file units]")
                               : tr("Value [%1]").arg(shown.join(QStringLiteral(", ")));
    };
    m_plot->setAxisTitle(QwtAxis::YLeft,
                         axisTitle(leftUnit ? QStringList{*leftUnit} : QStringList{}));
    m_plot->setAxisVisible(QwtAxis::YRight, !rightUnits.isEmpty());
    m_plot->setAxisTitle(QwtAxis::YRight, axisTitle(rightUnits));
    m_plot->setAxisVisible(QwtAxis::XBottom, anyTime || m_curves.empty());
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("Time [s]"));
    m_plot->setAxisVisible(QwtAxis::XTop, !allTime);
    m_plot->setAxisTitle(QwtAxis::XTop, tr("Sample"));
    m_plot->replot();
    m_previewStatus->setVisible(m_previewIds.empty());
    if (m_previewIds.empty())
        m_previewStatus->setText(tr("Select channels in the table to preview them."));
    emit previewReady();
}

const QwtPlotCurve *ImportDialog::previewCurve(const std::string &id) const
{
    for (size_t i = 0; i < m_curveIds.size(); ++i)
        if (m_curveIds[i] == id)
            return m_curves[i];
    return nullptr;
}

} // namespace torsion::app
