#include "app/brdf_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "core/albedo.h"

namespace pbr::app {

namespace {

const ImU32 kChannelColors[3] = {IM_COL32(240, 80, 80, 255), IM_COL32(80, 220, 80, 255),
                                 IM_COL32(90, 140, 255, 255)};
const ImU32 kAxisColor = IM_COL32(128, 128, 128, 255);
const ImU32 kIncidentColor = IM_COL32(255, 210, 60, 255);
// log scale: r = log10(1 + f / kLogFloor); f = 0.01 (a dark diffuse) is one decade up.
constexpr float kLogFloor = 0.01f;

float plotRadius(float value, bool logScale) {
    value = std::max(value, 0.0f);
    return logScale ? std::log10(1.0f + value / kLogFloor) : value;
}

}  // namespace

std::vector<CurveSample> incidencePlaneSlice(const Material& material, bool energyCompensation,
                                             float thetaIDeg, int count) {
    shading::BsdfParams params = shading::makeBsdfParams(material, energyCompensation);
    glm::vec3 wi = directionFromTheta(-thetaIDeg);
    std::vector<CurveSample> slice;
    slice.reserve(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        float theta = -90.0f + 180.0f * static_cast<float>(i) / static_cast<float>(count - 1);
        // Stay a hair above the horizon, where cos theta_o = 0 makes the microfacet terms 0/0.
        theta = std::clamp(theta, -89.9f, 89.9f);
        glm::vec3 wo = directionFromTheta(theta);
        slice.push_back({theta, shading::evalBsdfReflection(params, wo, wi)});
    }
    return slice;
}

std::vector<CurveSample> albedoCurve(const Material& material, bool energyCompensation, int count,
                                     int samplesPerPoint) {
    shading::BsdfParams params = shading::makeBsdfParams(material, energyCompensation);
    std::vector<CurveSample> curve;
    curve.reserve(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        float theta = 89.0f * static_cast<float>(i) / static_cast<float>(count - 1);
        AlbedoEstimate a = directionalAlbedo(params, directionFromTheta(theta), samplesPerPoint,
                                             static_cast<uint64_t>(i) + 1u);
        curve.push_back({theta, a.mean});
    }
    return curve;
}

void drawPolarPlot(const char* id, const std::vector<CurveSample>& slice, float thetaIDeg,
                   bool logScale, float size) {
    ImGui::PushID(id);
    ImVec2 origin = ImGui::GetCursorScreenPos();
    // Width x (half the width + a margin): the upper half-disc of radius width / 2.
    ImVec2 extent(size, size * 0.5f + 8.0f);
    ImGui::InvisibleButton("canvas", extent);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    ImVec2 center(origin.x + extent.x * 0.5f, origin.y + extent.y - 4.0f);
    float maxRadius = 1e-6f;
    for (const CurveSample& s : slice)
        for (int c = 0; c < 3; ++c)
            maxRadius = std::max(maxRadius, plotRadius(s.value[c], logScale));
    float scale = (extent.x * 0.5f - 4.0f) / maxRadius;
    // Axes: the surface line and the normal, then the incident direction.
    draw->AddLine(ImVec2(origin.x, center.y), ImVec2(origin.x + extent.x, center.y), kAxisColor);
    draw->AddLine(center, ImVec2(center.x, origin.y), kAxisColor);
    float radiusPx = extent.x * 0.5f - 4.0f;
    // Half and full scale, over the upper hemisphere only (the plot's canvas ends at the surface).
    for (float fraction : {0.5f, 1.0f}) {
        draw->PathArcTo(center, radiusPx * fraction, 3.14159265f, 2.0f * 3.14159265f, 48);
        draw->PathStroke(IM_COL32(70, 70, 70, 255), 0, 1.0f);
    }
    float thetaI = glm::radians(thetaIDeg);
    draw->AddLine(
        center,
        ImVec2(center.x - radiusPx * std::sin(thetaI), center.y - radiusPx * std::cos(thetaI)),
        kIncidentColor, 2.0f);
    std::vector<ImVec2> points(slice.size());
    for (int c = 0; c < 3; ++c) {
        for (size_t i = 0; i < slice.size(); ++i) {
            float theta = glm::radians(slice[i].thetaDeg);
            float r = plotRadius(slice[i].value[c], logScale) * scale;
            points[i] = ImVec2(center.x + r * std::sin(theta), center.y - r * std::cos(theta));
        }
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), kChannelColors[c], 0,
                          1.5f);
    }
    float peak = 0.0f;
    for (const CurveSample& s : slice)
        peak = std::max(peak, std::max(s.value.x, std::max(s.value.y, s.value.z)));
    char label[64];
    std::snprintf(label, sizeof label, "max f = %.3g sr^-1", static_cast<double>(peak));
    draw->AddText(ImVec2(origin.x + 2.0f, origin.y), IM_COL32(200, 200, 200, 255), label);
    ImGui::PopID();
}

void drawAlbedoPlot(const char* id, const std::vector<CurveSample>& curve, float width,
                    float height) {
    ImGui::PushID(id);
    ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("canvas", ImVec2(width, height));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    // y axis 0..1 (energy conservation bounds the albedo by 1), x axis theta_o 0..90 deg.
    auto toScreen = [&](float thetaDeg, float value) {
        return ImVec2(origin.x + width * thetaDeg / 90.0f,
                      origin.y + height * (1.0f - std::clamp(value, 0.0f, 1.05f) / 1.05f));
    };
    draw->AddRect(origin, ImVec2(origin.x + width, origin.y + height), kAxisColor);
    draw->AddLine(toScreen(0.0f, 1.0f), toScreen(90.0f, 1.0f), IM_COL32(90, 90, 90, 255));
    std::vector<ImVec2> points(curve.size());
    for (int c = 0; c < 3; ++c) {
        for (size_t i = 0; i < curve.size(); ++i)
            points[i] = toScreen(curve[i].thetaDeg, curve[i].value[c]);
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), kChannelColors[c], 0,
                          1.5f);
    }
    ImGui::PopID();
}

}  // namespace pbr::app
