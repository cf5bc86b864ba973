// flip_color.h — the colour spaces FLIP works in (Andersson et al. 2020, "FLIP: A Difference
// Evaluator for Alternating Images", HPG 2020, sec. 3): linear sRGB <-> CIE XYZ (D65), the
// linearised opponent space YCxCz where the contrast sensitivity filters act, CIELAB with the Hunt
// adjustment, and the HyAB distance. Linear sRGB is pbrview's linear Rec.709; sRGB encoding itself
// stays in shaders/shared/color.glsl.
#pragma once

#include <glm/glm.hpp>

namespace pbr::diff {

// IEC 61966-2-1 primaries with the D65 white point; the white (X_n, Y_n, Z_n) is the image of
// linear RGB (1, 1, 1), so Y_n = 1.
glm::vec3 linearRgbToXyz(glm::vec3 rgb);
glm::vec3 xyzToLinearRgb(glm::vec3 xyz);

// YCxCz (Andersson et al. 2020, eq. 1): CIELAB without its cube root, i.e. linear in XYZ:
// Y = 116 Y/Y_n - 16, Cx = 500 (X/X_n - Y/Y_n), Cz = 200 (Y/Y_n - Z/Z_n).
glm::vec3 xyzToYcxcz(glm::vec3 xyz);
glm::vec3 ycxczToXyz(glm::vec3 ycxcz);

// CIE 1976 L*a*b* relative to D65.
glm::vec3 xyzToLab(glm::vec3 xyz);

// Hunt adjustment (Andersson et al. 2020, eq. 4): chroma shrinks with lightness, a' = 0.01 L a,
// b' = 0.01 L b, so that dark colours differ less.
glm::vec3 huntAdjust(glm::vec3 lab);

// HyAB distance (Abasi et al. 2020; FLIP eq. 5): |dL| + sqrt(da^2 + db^2).
float hyab(glm::vec3 labA, glm::vec3 labB);

// HyAB between Hunt-adjusted pure green and pure blue: the largest distance in the RGB cube, the
// "c_max" that FLIP's error redistribution normalises by (before raising to q_c).
float flipMaxHyab();

}  // namespace pbr::diff
