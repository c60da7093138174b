#include "length_field.h"

#include <QDoubleSpinBox>

#include <algorithm>
#include <cmath>

#include "vtp/roadmap/scene_scale.h"

namespace vtp::studio {

void applyLengthUnit(QDoubleSpinBox* box, const LengthField& metres, double unit, bool suffix) {
  const int shift = static_cast<int>(std::lround(std::log10(unit)));
  // Decimals first: a range end or a value with more decimals than the box shows is rounded.
  box->setDecimals(std::clamp(metres.decimals - shift, 1, 12));
  box->setRange(metres.lo * unit, metres.hi * unit);
  box->setSingleStep(metres.step * unit);
  if (suffix) box->setSuffix(" " + lengthUnitText(unit));
}

QString lengthUnitText(double unit) {
  return QString::fromLatin1(lengthUnitName(unit));
}

}  // namespace vtp::studio
