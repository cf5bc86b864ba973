// scripted_settings.h — `--set key=value` of `pbrview gui`: the same change a slider or combo box
// of the panel makes, so scripted runs (the tests, the benchmark) exercise the panel's paths.
//
// Keys: every material parameter (materialParameters(): metallic, roughness, ...), baseColor
// (r,g,b) and model (disney|lambert); and the view settings
//   exposure (EV), rotation (environment, degrees), tonemap (linear|aces|neutral),
//   background (env|blur|transparent|color:r,g,b), view (raster|trace|split|diff),
//   split (divider, 0..1), azimuth, elevation, distance, fov (camera), thetaI (polar plot, deg),
//   energyCompensation (true|false), flip (true: FLIP heat map, false: |difference|),
//   rasterScale (0.25..1), msaa (1|2|4), adaptive (true|false), refine (true|false: refine a
//   still raster view), help (true|false: the overlay).
#pragma once

#include <string_view>

#include "app/app_state.h"

namespace pbr::app {

// Throws pbr::Error naming "--set" and the key for an unknown key or a bad value.
void applySetting(AppState& state, std::string_view assignment);

}  // namespace pbr::app
