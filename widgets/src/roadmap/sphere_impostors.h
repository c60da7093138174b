#pragma once
// Sphere impostors: the shader replacements that make vtkOpenGLSphereMapper (VTK 9.1)
// cheaper on llvmpipe (sphere_impostors.cpp says how and what was measured). Private to
// vtp_widgets.

class vtkLightCollection;
class vtkOpenGLShaderProperty;

namespace vtp {

// The shader replacements of the impostors: exact (VTK's ray cast with discard and
// gl_FragDepth, for depth peeling) or for order-independent blending.
void setImpostorShading(vtkOpenGLShaderProperty* sp, vtkLightCollection* lights, bool exact);

}  // namespace vtp
