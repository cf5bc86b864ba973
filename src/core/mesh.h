// mesh.h — triangle meshes for both renderers, loaded from glTF 2.0 with tinygltf.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pbr {

// One indexed triangle list in world space (node transforms applied), all attributes per vertex.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // unit length
    std::vector<glm::vec2> uvs;       // (0,0) where the file has none
    std::vector<glm::vec4> tangents;  // xyz unit tangent, w = bitangent sign (glTF convention)
    std::vector<uint32_t> indices;    // 3 per triangle
};

// "sphere", "sphere-mesh" (the sphere's glTF UV sphere, 128 x 64 segments, as triangles) and
// "shaderball" (assets/models/), or a path to a .gltf/.glb. Every primitive of every
// mesh node is merged into one Mesh (the previewed material overrides the file's materials).
// Missing normals are computed (area-weighted), missing tangents generated from UVs (or from an
// arbitrary orthonormal frame where UVs are absent). Throws pbr::Error on unreadable or invalid
// files.
Mesh loadModel(const std::string& nameOrPath);

// True for the built-in "sphere": both renderers draw it as the exact unit sphere at the origin
// (shaders/shared/sphere.glsl); its glTF UV sphere, loaded as "sphere-mesh" or by file path, is
// a mesh like any other.
bool isAnalyticSphere(const std::string& nameOrPath);

// Axis-aligned bounds, for framing the camera.
void meshBounds(const Mesh& mesh, glm::vec3& lo, glm::vec3& hi);

}  // namespace pbr
