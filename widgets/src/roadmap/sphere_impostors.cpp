#include "sphere_impostors.h"

#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkOpenGLShaderProperty.h>

#include <string>

namespace vtp {
namespace {

// Sphere impostors: vtkOpenGLSphereMapper (VTK 9.1) with shader replacements that make it
// cheaper on llvmpipe. They replace text of VTK 9.1's templates (its //VTK:: tags and two
// lines of its code); where a line is not found, VTK's own code stays, correct but slower
// (the tags are in every VTK 9 template). They cut the impostors' frame time by about a
// third (4,048 spheres alone at 1024 x 768: 68 to 45 ms, 13,552: 94 to 70 ms). A hexagon
// around the silhouette (1.1 instead of 1.65 times its area) was slower than the
// triangle: llvmpipe pays per triangle.

// Geometry shader: VTK's triangle surrounds the circle of radius r through the center,
// facing the eye; a sphere near the eye has a larger silhouette there,
// r / sqrt(1 - r^2 / d^2), and was cut at the triangle's sides. The same triangle around
// the silhouette, inserted before VTK's, which it leaves unreached.
constexpr const char* kImpostorTriangle = R"(
  float silhouette = radiusVCGSOutput;
  if (cameraParallel == 0) {
    float rd = radiusVCGSOutput / max(length(gl_in[0].gl_Position.xyz), 1e-30);
    silhouette = radiusVCGSOutput / sqrt(max(1.0 - rd * rd, 0.01));
  }
  const vec2 corner[3] = vec2[3](vec2(-1.73205, -1.0), vec2(1.73205, -1.0), vec2(0.0, 2.0));
  for (int k = 0; k < 3; ++k) {
    vertexVCGSOutput = gl_in[0].gl_Position + silhouette * (corner[k].x * base1 + corner[k].y * base2);
    gl_Position = VCDCMatrix * vertexVCGSOutput;
    EmitVertex();
  }
  EndPrimitive();
  return;
)";

// Fragment shader, in the translucent pass without depth peeling (order-independent
// blending, no depth writes): the ray cast without VTK's discard and gl_FragDepth. A pixel
// outside the sphere gets opacity 0 (`cover`), which adds nothing to the blend, and the
// last discard of that pass (opacity <= 0) is switched off: discarding cost more than
// blending nothing. The triangle's depth tests against the scene like the sphere's surface:
// spheres do not enter the geometry, so nothing lies between the two. Replaces
// //VTK::Depth::Impl with VTK's variables: vertexVC becomes the surface point.
constexpr const char* kImpostorRay = R"(
  vec3 rayDir = cameraParallel != 0 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  vec3 fromCenter = (vertexVC.xyz - centerVCVSOutput) / radiusVCVSOutput;
  float rayB = dot(fromCenter, rayDir);
  float rayDisc = rayB * rayB - dot(fromCenter, fromCenter) + 1.0;
  float cover = step(0.0, rayDisc);
  vec3 normalVCVSOutput = fromCenter - (rayB + sqrt(max(rayDisc, 0.0))) * rayDir;
  vertexVC.xyz = centerVCVSOutput + radiusVCVSOutput * normalVCVSOutput;
)";

// The lighting of VTK 9.1's fragment shader for `lights` directional lights (its uniforms
// lightColorN, lightDirectionVCN) with the specular power 1 of the spheres' property folded
// in: the same colours without one pow() per light and pixel (the light kit has 5 lights).
// Replaces //VTK::Light::Impl; with `cover`, its opacity is multiplied by cover (see
// kImpostorRay). Assumes what the constructor sets up: directional lights only, all on.
std::string impostorLighting(vtkLightCollection* lights, bool cover) {
  std::string code =
      "  vec3 diffuse = vec3(0.0);\n"
      "  vec3 specular = vec3(0.0);\n"
      "  vec3 toEye = normalize(-vertexVC.xyz);\n";
  for (int i = 0; i < lights->GetNumberOfItems(); ++i) {
    const std::string n = std::to_string(i);
    code += "  {\n    float df = max(0.0, dot(normalVCVSOutput, -lightDirectionVC" + n +
            "));\n    diffuse += df * lightColor" + n +
            ";\n    specular += sign(df) * max(0.0, dot(reflect(lightDirectionVC" + n +
            ", normalVCVSOutput), toEye)) * lightColor" + n + ";\n  }\n";
  }
  code += "  fragOutput0 = vec4(ambientColor + diffuse * diffuseColor + specular * specularColor, ";
  return code + (cover ? "opacity * cover);\n" : "opacity);\n");
}

}  // namespace

// The shader replacements of the impostors: exact (VTK's ray cast with discard and
// gl_FragDepth, for depth peeling) or for order-independent blending (kImpostorRay).
void setImpostorShading(vtkOpenGLShaderProperty* sp, vtkLightCollection* lights, bool exact) {
  sp->ClearAllShaderReplacements();
  sp->AddGeometryShaderReplacement("// note 1.73205 = 2.0*cos(30)", true, kImpostorTriangle, false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, impostorLighting(lights, !exact),
                                   false);
  if (exact) return;
  sp->AddFragmentShaderReplacement("//VTK::Depth::Impl", true, kImpostorRay, false);
  sp->AddFragmentShaderReplacement("if (fragOutput0.a <= 0.0)", false, "if (false)", false);
}

}  // namespace vtp
