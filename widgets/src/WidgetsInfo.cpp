#include <torsion/widgets/WidgetsInfo.h>

#include <qwt_global.h>

namespace torsion::widgets {

std::string qwtVersion()
{
    return QWT_VERSION_STR;
}

} // namespace torsion::widgets
