#pragma once
// The Help menu's texts: a glossary of the method's words and a short tour of each stage,
// in plain words, with the thesis section each comes from.

#include <QString>

namespace vtp::studio {

// HTML: every term (portal, CCC, regions 1 to 4, frustum, occlusion map, texel, subDivide,
// alpha, rc, ...) with a sentence or two.
QString glossaryHtml();

// HTML: what the stage shows, how to step through it and what to look at; empty for an
// unknown stage.
QString stageTourHtml(const QString& stage);

}  // namespace vtp::studio
