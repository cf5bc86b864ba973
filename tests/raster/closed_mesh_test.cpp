// isClosedOutward decides whether the forward pass culls back faces, so a false "closed" would
// drop visible surfaces: each case below is a way a mesh can fail to be a closed outward surface.
#include <algorithm>
#include <utility>

#include <gtest/gtest.h>

#include "core/mesh.h"
#include "raster/closed_mesh.h"

namespace {

using pbr::Mesh;
using pbr::raster::isClosedOutward;

TEST(ClosedMesh, TheShippedSphereIsClosedAcrossItsUvSeam) {
    // Its seam vertices differ in the last bits, so this also checks the position welding.
    EXPECT_TRUE(isClosedOutward(pbr::loadModel("sphere")));
}

TEST(ClosedMesh, AMissingTriangleOpensTheMesh) {
    Mesh mesh = pbr::loadModel("sphere");
    mesh.indices.resize(mesh.indices.size() - 3);
    EXPECT_FALSE(isClosedOutward(mesh));
}

TEST(ClosedMesh, InsideOutWindingIsNotOutward) {
    Mesh mesh = pbr::loadModel("sphere");
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    EXPECT_FALSE(isClosedOutward(mesh));
}

TEST(ClosedMesh, OneFlippedTriangleIsInconsistent) {
    Mesh mesh = pbr::loadModel("sphere");
    std::swap(mesh.indices[1], mesh.indices[2]);
    EXPECT_FALSE(isClosedOutward(mesh));
}

TEST(ClosedMesh, AnOpenModelIsNotClosed) {
    // The shader ball has edges that no second triangle shares in reverse (914 of them before
    // welding): it keeps the two-sided, unculled pass.
    EXPECT_FALSE(isClosedOutward(pbr::loadModel("shaderball")));
}

TEST(ClosedMesh, ATetrahedronIsClosed) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    // Counter-clockwise seen from outside.
    mesh.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    EXPECT_TRUE(isClosedOutward(mesh));
    mesh.indices.push_back(0);  // not a triangle list any more
    EXPECT_FALSE(isClosedOutward(mesh));
}

}  // namespace
