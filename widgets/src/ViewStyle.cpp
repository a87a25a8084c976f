#include <torsion/widgets/ViewStyle.h>

#include <array>

namespace torsion::widgets::style {

QColor casingColour()
{
    return {31, 90, 200};
}

QColor ringColour()
{
    return {230, 90, 20};
}

QColor seriesColour(int index)
{
    // Colour-blind-friendly qualitative palette (Okabe-Ito order, black last).
    static const std::array<QColor, 8> palette{
        QColor(0, 114, 178), QColor(213, 94, 0),   QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(230, 159, 0), QColor(86, 180, 233), QColor(140, 60, 20), QColor(40, 40, 40)};
    const auto n = static_cast<int>(palette.size());
    return palette[static_cast<size_t>(((index % n) + n) % n)];
}

QColor illConditionedColour()
{
    return {200, 0, 0};
}

} // namespace torsion::widgets::style
