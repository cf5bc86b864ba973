// brdf_plots.h — BRDF Explorer-style plots of the current material (Burley's BRDF Explorer,
// Disney 2012): the BRDF in the incidence plane as a polar plot for an adjustable theta_i, and
// the directional albedo over theta_o. Values come from the shared BSDF (core/shading.h) and
// core/albedo.h, the same code the path tracer shades with.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/material_io.h"

namespace pbr::app {

struct CurveSample {
    float thetaDeg;  // signed: negative on the incident side of the normal
    glm::vec3 value;
};

// f(wi, wo) for wi at -thetaIDeg in the x-z plane and wo swept over [-90, 90] deg in the same
// plane (`count` points, ends included), i.e. the incidence-plane slice of BRDF Explorer.
std::vector<CurveSample> incidencePlaneSlice(const Material& material, bool energyCompensation,
                                             float thetaIDeg, int count);

// Directional albedo (reflection + transmission) at theta_o in [0, 89] deg (`count` points), by
// directionalAlbedo() with `samplesPerPoint` stratified samples and a fixed seed.
std::vector<CurveSample> albedoCurve(const Material& material, bool energyCompensation, int count,
                                     int samplesPerPoint);

// ImGui widgets drawing the curves (one line per colour channel) into the current window.
// logScale plots log10(1 + f / fMin)-style compressed radii so that a mirror peak and the diffuse
// floor are both visible.
void drawPolarPlot(const char* id, const std::vector<CurveSample>& slice, float thetaIDeg,
                   bool logScale, float size);
void drawAlbedoPlot(const char* id, const std::vector<CurveSample>& curve, float width,
                    float height);

}  // namespace pbr::app
