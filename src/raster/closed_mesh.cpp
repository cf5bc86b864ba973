#include "raster/closed_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace pbr::raster {

namespace {

struct Cell {
    int64_t x, y, z;
    bool operator==(const Cell& other) const {
        return x == other.x && y == other.y && z == other.z;
    }
};

struct CellHash {
    size_t operator()(const Cell& c) const {
        uint64_t h = 1469598103934665603ull;  // FNV-1a over the three coordinates
        for (int64_t v : {c.x, c.y, c.z}) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull;
        return static_cast<size_t>(h);
    }
};

// Welds positions closer than `eps` (per axis) into one vertex id, through a grid of eps cells
// searched with their 26 neighbours.
std::vector<uint32_t> weldPositions(const std::vector<glm::vec3>& positions, float eps,
                                    std::vector<glm::vec3>& welded) {
    std::unordered_map<Cell, std::vector<uint32_t>, CellHash> grid;
    std::vector<uint32_t> ids(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        glm::vec3 p = positions[i];
        Cell c{static_cast<int64_t>(std::floor(p.x / eps)),
               static_cast<int64_t>(std::floor(p.y / eps)),
               static_cast<int64_t>(std::floor(p.z / eps))};
        uint32_t found = UINT32_MAX;
        for (int64_t dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
            for (int64_t dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
                for (int64_t dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
                    auto it = grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
                    if (it == grid.end()) continue;
                    for (uint32_t id : it->second) {
                        glm::vec3 d = glm::abs(welded[id] - p);
                        if (d.x <= eps && d.y <= eps && d.z <= eps) {
                            found = id;
                            break;
                        }
                    }
                }
        if (found == UINT32_MAX) {
            found = static_cast<uint32_t>(welded.size());
            welded.push_back(p);
            grid[c].push_back(found);
        }
        ids[i] = found;
    }
    return ids;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

bool isClosedOutward(const Mesh& mesh) {
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
    glm::vec3 lo, hi;
    meshBounds(mesh, lo, hi);
    // Seam vertices of a UV sphere differ in the last bits (sin 2pi != sin 0). 1e-6 of the
    // diagonal is far below the rasterizer's 1/256-pixel vertex snapping at any framing that
    // shows the model (the sphere at 1280x720: 2e-6 against 3e-3 units per pixel), so
    // vertices this close are one vertex to the rasterizer as well.
    const float eps = std::max(1e-6f * glm::length(hi - lo), 1e-30f);
    std::vector<glm::vec3> weldedPosition;
    std::vector<uint32_t> weldedId = weldPositions(mesh.positions, eps, weldedPosition);
    std::vector<uint32_t> parent(weldedPosition.size());
    std::iota(parent.begin(), parent.end(), 0u);
    // Directed edge (a, b) -> times used; a closed, consistently wound surface uses each once.
    std::unordered_map<uint64_t, int> edges;
    std::vector<std::array<uint32_t, 3>> triangles;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::array<uint32_t, 3> v;
        for (size_t k = 0; k < 3; ++k) {
            uint32_t index = mesh.indices[t + k];
            if (index >= weldedId.size()) return false;
            v[k] = weldedId[index];
        }
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;  // no area, no fragments
        for (size_t k = 0; k < 3; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % 3];
            if (++edges[(uint64_t(a) << 32) | b] > 1) return false;
            parent[findRoot(parent, a)] = findRoot(parent, b);
        }
        triangles.push_back(v);
    }
    if (triangles.empty()) return false;
    for (const auto& [edge, count] : edges) {
        uint64_t reverse = (edge << 32) | (edge >> 32);
        if (edges.find(reverse) == edges.end()) return false;
    }
    // Signed volume per connected surface (divergence theorem: sum of p0 . (p1 x p2) / 6);
    // positive means the counter-clockwise sides face outward.
    std::unordered_map<uint32_t, double> volume;
    for (const auto& v : triangles) {
        glm::dvec3 p0(weldedPosition[v[0]]), p1(weldedPosition[v[1]]), p2(weldedPosition[v[2]]);
        volume[findRoot(parent, v[0])] += glm::dot(p0, glm::cross(p1, p2));
    }
    for (const auto& [root, sixVolume] : volume)
        if (!(sixVolume > 0.0)) return false;
    return true;
}

}  // namespace pbr::raster
