#pragma once
// Length fields in the scene's unit (Planner::lengthUnit: 1 in metres, 1000 in
// millimetres). A field's range, step and decimals are given for a scene in metres and
// scaled by the unit, so that a millimetre scene's 150 mm camera radius reads 150, not the
// end of a range made for metres (the boxes had clamped it to 10, and an edit of any other
// field then planned with 10).

#include <QString>

class QDoubleSpinBox;

namespace vtp::studio {

struct LengthField {
  double lo = 0.0, hi = 1.0, step = 0.1;  // for a scene in metres
  int decimals = 2;                       // for a scene in metres
};

// Sets box's range, step and decimals for `unit` (decimals less log10(unit), at least 1),
// and its suffix to " m" or " units" when `suffix` is set. The box's value is kept when
// the new range holds it (the caller sets the values after).
void applyLengthUnit(QDoubleSpinBox* box, const LengthField& metres, double unit, bool suffix);

// "m" or "units" (lengthUnitName), for labels: "camera radius (units)".
QString lengthUnitText(double unit);

}  // namespace vtp::studio
