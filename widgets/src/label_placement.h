#pragma once
// Label placement for every view's 3D labels (Layers::addLabel, in a view's label
// renderer). Before the label renderer draws, each label takes the first of twelve places
// around its anchor (right and above, as designed; left and above; right and below; left
// and below; centred above; centred below; right and left at its height; then below and
// above, a line further out) whose letters lie inside the view and clear of
// the overlays (the window's texts, legends, colour bars and inset views) and of the labels
// placed before it; where none is, the place that covers least. Its font and offsets follow
// the view's text scale (view_text::textScale), as the overlay's do. The screenshot
// sidecar's boxes (offscreen.cpp) record where they went, and the layout test checks them.
// Private to vtp_widgets.

class vtkRenderer;

namespace vtp {

// Places r's labels before each of its renders (an observer of its StartEvent).
void installLabelPlacer(vtkRenderer* labels);
// Places them now.
void placeLabels(vtkRenderer* labels);

}  // namespace vtp
