// mesh.cpp — glTF 2.0 (.gltf/.glb) to one world-space triangle list, through tinygltf.
//
// tinygltf is compiled here (TINYGLTF_IMPLEMENTATION, this TU only) WITHOUT stb_image: the
// previewed material overrides the file's materials, so textures are never decoded, and the one
// stb_image implementation stays in src/image/stb_impl.cpp.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "core/mesh.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/paths.h"

namespace pbr {

namespace fs = std::filesystem;

namespace {

// Textures are not used (see the top of the file); accept every image without decoding it.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

struct Loader {
    const tinygltf::Model& model;
    std::string where;  // the file, quoted, for messages
    Mesh mesh;
    std::vector<bool> needsTangent;  // per merged vertex: the file gave no TANGENT
    int skippedPrimitives = 0;

    [[noreturn]] void fail(const std::string& what) const { throw Error(where + ": " + what); }

    // Reads accessor `index` as `width`-component floats (FLOAT, or normalized integers as
    // glTF 2.0 section 3.11 allows for UVs), checking every byte it touches lies in the buffer.
    std::vector<float> readFloats(int index, int width, const char* what) const {
        const tinygltf::Accessor& accessor = accessorAt(index);
        if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type)) != width) {
            fail(std::string(what) + " accessor has the wrong type");
        }
        std::vector<float> out(accessor.count * static_cast<size_t>(width));
        auto bytes = elementBytes(accessor, what);
        for (size_t i = 0; i < accessor.count; ++i) {
            const unsigned char* src = bytes.first + i * bytes.second;
            for (int c = 0; c < width; ++c) {
                float& v = out[i * static_cast<size_t>(width) + static_cast<size_t>(c)];
                switch (accessor.componentType) {
                    case TINYGLTF_COMPONENT_TYPE_FLOAT:
                        std::memcpy(&v, src + 4 * c, 4);
                        break;
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                        v = float(src[c]) / 255.0f;
                        break;
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                        uint16_t u;
                        std::memcpy(&u, src + 2 * c, 2);
                        v = float(u) / 65535.0f;
                        break;
                    }
                    default:
                        fail(std::string(what) + " accessor has an unsupported component type");
                }
                if (!std::isfinite(v)) fail(std::string(what) + " contains NaN or infinity");
            }
        }
        return out;
    }

    std::vector<uint32_t> readIndices(int index, size_t vertexCount) const {
        const tinygltf::Accessor& accessor = accessorAt(index);
        if (accessor.type != TINYGLTF_TYPE_SCALAR) fail("index accessor is not SCALAR");
        auto bytes = elementBytes(accessor, "index");
        std::vector<uint32_t> out(accessor.count);
        for (size_t i = 0; i < accessor.count; ++i) {
            const unsigned char* src = bytes.first + i * bytes.second;
            switch (accessor.componentType) {
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                    out[i] = src[0];
                    break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    uint16_t u;
                    std::memcpy(&u, src, 2);
                    out[i] = u;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
                    std::memcpy(&out[i], src, 4);
                    break;
                default:
                    fail("index accessor has an unsupported component type");
            }
            if (out[i] >= vertexCount) fail("index " + std::to_string(out[i]) + " out of range");
        }
        return out;
    }

    const tinygltf::Accessor& accessorAt(int index) const {
        if (index < 0 || size_t(index) >= model.accessors.size()) fail("accessor out of range");
        const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
        if (accessor.sparse.isSparse) fail("sparse accessors are not supported");
        return accessor;
    }

    // Start of the accessor's data and its stride, after checking the last element fits.
    std::pair<const unsigned char*, size_t> elementBytes(const tinygltf::Accessor& accessor,
                                                         const char* what) const {
        if (accessor.bufferView < 0 || size_t(accessor.bufferView) >= model.bufferViews.size()) {
            fail(std::string(what) + " accessor has no buffer view");
        }
        const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
            fail(std::string(what) + " buffer view has no buffer");
        }
        const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
        int stride = accessor.ByteStride(view);
        size_t element =
            size_t(tinygltf::GetComponentSizeInBytes(uint32_t(accessor.componentType))) *
            size_t(tinygltf::GetNumComponentsInType(uint32_t(accessor.type)));
        size_t start = view.byteOffset + accessor.byteOffset;
        if (stride <= 0 || accessor.count == 0 ||
            start + size_t(stride) * (accessor.count - 1) + element > data.size() ||
            accessor.byteOffset + size_t(stride) * (accessor.count - 1) + element >
                view.byteLength) {
            fail(std::string(what) + " accessor reads outside its buffer (truncated file?)");
        }
        return {data.data() + start, size_t(stride)};
    }

    void addPrimitive(const tinygltf::Primitive& primitive, const glm::mat4& world) {
        int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        auto position = primitive.attributes.find("POSITION");
        if (mode != TINYGLTF_MODE_TRIANGLES || position == primitive.attributes.end()) {
            ++skippedPrimitives;  // points, lines, strips, fans: not a surface we shade
            return;
        }
        std::vector<float> p = readFloats(position->second, 3, "POSITION");
        const size_t count = p.size() / 3;
        const size_t base = mesh.positions.size();
        if (base + count > std::numeric_limits<uint32_t>::max()) fail("too many vertices");

        std::vector<uint32_t> local;
        if (primitive.indices >= 0) {
            local = readIndices(primitive.indices, count);
        } else {
            for (size_t i = 0; i < count; ++i) local.push_back(uint32_t(i));
        }
        if (local.size() % 3 != 0) fail("triangle list whose index count is not a multiple of 3");

        // Normals transform by the inverse transpose (they are covectors); a mirroring transform
        // (negative determinant) turns the winding around, so flip it back to keep CCW = front.
        const glm::mat3 linear(world);
        const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
        const bool mirrored = glm::determinant(linear) < 0.0f;
        for (size_t i = 0; i < count; ++i) {
            mesh.positions.push_back(
                glm::vec3(world * glm::vec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0f)));
        }
        for (size_t t = 0; t + 2 < local.size(); t += 3) {
            uint32_t a = local[t], b = local[t + 1], c = local[t + 2];
            if (mirrored) std::swap(b, c);
            for (uint32_t v : {a, b, c}) mesh.indices.push_back(uint32_t(base) + v);
        }

        auto attribute = [&](const char* name) {
            auto it = primitive.attributes.find(name);
            return it == primitive.attributes.end() ? -1 : it->second;
        };
        auto checkCount = [&](const std::vector<float>& values, int width, const char* name) {
            if (values.size() != count * size_t(width))
                fail(std::string(name) + " count differs from POSITION");
        };
        if (int uv = attribute("TEXCOORD_0"); uv >= 0) {
            std::vector<float> t = readFloats(uv, 2, "TEXCOORD_0");
            checkCount(t, 2, "TEXCOORD_0");
            for (size_t i = 0; i < count; ++i) mesh.uvs.emplace_back(t[2 * i], t[2 * i + 1]);
        } else {
            mesh.uvs.resize(base + count, glm::vec2(0.0f));
        }
        if (int n = attribute("NORMAL"); n >= 0) {
            std::vector<float> v = readFloats(n, 3, "NORMAL");
            checkCount(v, 3, "NORMAL");
            for (size_t i = 0; i < count; ++i) {
                mesh.normals.push_back(
                    safeNormalize(normalMatrix * glm::vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2])));
            }
        } else {
            computeNormals(base, count);
        }
        if (int tg = attribute("TANGENT"); tg >= 0) {
            std::vector<float> v = readFloats(tg, 4, "TANGENT");
            checkCount(v, 4, "TANGENT");
            // Tangents are surface directions: they transform by the matrix itself; mirroring
            // flips the bitangent's handedness.
            for (size_t i = 0; i < count; ++i) {
                glm::vec3 tangent = linear * glm::vec3(v[4 * i], v[4 * i + 1], v[4 * i + 2]);
                float sign = (v[4 * i + 3] < 0.0f) != mirrored ? -1.0f : 1.0f;
                mesh.tangents.emplace_back(tangent, sign);
            }
            needsTangent.resize(base + count, false);
        } else {
            mesh.tangents.resize(base + count, glm::vec4(0.0f));
            needsTangent.resize(base + count, true);
        }
    }

    static glm::vec3 safeNormalize(glm::vec3 v) {
        float length = glm::length(v);
        return length > 0.0f ? v / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }

    // Area-weighted vertex normals over this primitive's triangles: the un-normalised cross
    // product has length 2 * area.
    void computeNormals(size_t base, size_t count) {
        std::vector<glm::vec3> sum(count, glm::vec3(0.0f));
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            if (mesh.indices[t] < base) continue;
            const uint32_t* tri = &mesh.indices[t];
            glm::vec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                     mesh.positions[tri[2]] - mesh.positions[tri[0]]);
            for (int k = 0; k < 3; ++k) sum[tri[k] - base] += n;
        }
        for (const glm::vec3& n : sum) mesh.normals.push_back(safeNormalize(n));
    }

    // Tangents where the file has none: per-triangle dP/du from the UVs (Lengyel, "Computing
    // Tangent Space Basis Vectors for an Arbitrary Mesh", 2001), summed per vertex, then
    // Gram-Schmidt against the normal; w from the handedness of the summed dP/dv. Where UVs are
    // absent or degenerate, any frame orthogonal to the normal (Duff et al., JCGT 2017).
    void generateTangents() {
        const size_t n = mesh.positions.size();
        std::vector<glm::vec3> sumU(n, glm::vec3(0.0f)), sumV(n, glm::vec3(0.0f));
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            const uint32_t* tri = &mesh.indices[t];
            if (!needsTangent[tri[0]] && !needsTangent[tri[1]] && !needsTangent[tri[2]]) continue;
            glm::vec3 e1 = mesh.positions[tri[1]] - mesh.positions[tri[0]];
            glm::vec3 e2 = mesh.positions[tri[2]] - mesh.positions[tri[0]];
            glm::vec2 d1 = mesh.uvs[tri[1]] - mesh.uvs[tri[0]];
            glm::vec2 d2 = mesh.uvs[tri[2]] - mesh.uvs[tri[0]];
            float det = d1.x * d2.y - d2.x * d1.y;
            if (std::fabs(det) < 1e-20f) continue;  // no UV parametrisation on this triangle
            glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
            glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
            for (int k = 0; k < 3; ++k) {
                sumU[tri[k]] += dPdu;
                sumV[tri[k]] += dPdv;
            }
        }
        for (size_t i = 0; i < n; ++i) {
            const glm::vec3 normal = mesh.normals[i];
            if (!needsTangent[i]) {
                glm::vec3 t = glm::vec3(mesh.tangents[i]);
                t -= normal * glm::dot(normal, t);
                if (glm::length(t) > 1e-12f) {
                    mesh.tangents[i] = glm::vec4(glm::normalize(t), mesh.tangents[i].w);
                    continue;
                }
            }
            glm::vec3 t = sumU[i] - normal * glm::dot(normal, sumU[i]);
            if (glm::length(t) > 1e-12f * (1.0f + glm::length(sumU[i]))) {
                t = glm::normalize(t);
                // glTF's v grows downwards (UV origin top-left) while its bitangent
                // cross(N, T) * w points "up" the texture, i.e. along -dP/dv.
                float w = glm::dot(glm::cross(normal, t), sumV[i]) > 0.0f ? -1.0f : 1.0f;
                mesh.tangents[i] = glm::vec4(t, w);
            } else {
                float sign = std::copysign(1.0f, normal.z);
                float a = -1.0f / (sign + normal.z);
                float b = normal.x * normal.y * a;
                mesh.tangents[i] = glm::vec4(1.0f + sign * normal.x * normal.x * a, sign * b,
                                             -sign * normal.x, 1.0f);
            }
        }
    }

    void addNode(int index, const glm::mat4& parent, int depth) {
        if (index < 0 || size_t(index) >= model.nodes.size()) fail("node index out of range");
        if (depth > 256) fail("node hierarchy too deep (a cycle?)");
        const tinygltf::Node& node = model.nodes[size_t(index)];
        glm::mat4 local(1.0f);
        if (node.matrix.size() == 16) {
            for (int k = 0; k < 16; ++k) glm::value_ptr(local)[k] = float(node.matrix[size_t(k)]);
        } else {
            // glTF 2.0 section 3.5.3: M = T * R * S, rotation a unit quaternion (x, y, z, w).
            glm::mat4 t(1.0f), r(1.0f), s(1.0f);
            if (node.translation.size() == 3) {
                t[3] = glm::vec4(float(node.translation[0]), float(node.translation[1]),
                                 float(node.translation[2]), 1.0f);
            }
            if (node.rotation.size() == 4) {
                glm::quat q(float(node.rotation[3]), float(node.rotation[0]),
                            float(node.rotation[1]), float(node.rotation[2]));
                r = glm::mat4_cast(glm::normalize(q));
            }
            if (node.scale.size() == 3) {
                s[0][0] = float(node.scale[0]);
                s[1][1] = float(node.scale[1]);
                s[2][2] = float(node.scale[2]);
            }
            local = t * r * s;
        }
        const glm::mat4 world = parent * local;
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size()) fail("mesh index out of range");
            for (const tinygltf::Primitive& primitive :
                 model.meshes[size_t(node.mesh)].primitives) {
                addPrimitive(primitive, world);
            }
        }
        for (int child : node.children) addNode(child, world, depth + 1);
    }
};

fs::path resolveModel(const std::string& nameOrPath) {
    if (nameOrPath == "sphere" || nameOrPath == "shaderball") {
        return assetsDir() / "models" / (nameOrPath + ".gltf");
    }
    if (nameOrPath == "sphere-mesh") return assetsDir() / "models" / "sphere.gltf";
    fs::path path(nameOrPath);
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".gltf" && ext != ".glb") {
        throw Error("unknown model '" + nameOrPath +
                    "' (use sphere, sphere-mesh, shaderball, or a .gltf/.glb file)");
    }
    return path;
}

}  // namespace

bool isAnalyticSphere(const std::string& nameOrPath) {
    return nameOrPath == "sphere";
}

Mesh loadModel(const std::string& nameOrPath) {
    const fs::path path = resolveModel(nameOrPath);
    std::string where = "'";
    where.append(path.string()).push_back('\'');
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(where + ": model file not found");

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = path.extension() == ".glb" || path.extension() == ".GLB";
    bool ok = binary ? gltf.LoadBinaryFromFile(&model, &err, &warn, path.string())
                     : gltf.LoadASCIIFromFile(&model, &err, &warn, path.string());
    if (!ok) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        throw Error(where + ": invalid glTF (" + (err.empty() ? "unreadable" : err) + ")");
    }

    Loader loader{model, where, {}, {}, 0};
    const glm::mat4 identity(1.0f);
    if (!model.scenes.empty()) {
        size_t scene = model.defaultScene >= 0 ? size_t(model.defaultScene) : 0;
        if (scene >= model.scenes.size()) loader.fail("default scene out of range");
        for (int node : model.scenes[scene].nodes) loader.addNode(node, identity, 0);
    } else {
        // No scene: every root node (one that is nobody's child) is drawn.
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes) {
            for (int child : node.children) {
                if (child >= 0 && size_t(child) < isChild.size()) isChild[size_t(child)] = true;
            }
        }
        for (size_t i = 0; i < model.nodes.size(); ++i) {
            if (!isChild[i]) loader.addNode(int(i), identity, 0);
        }
    }
    if (loader.skippedPrimitives > 0) {
        std::fprintf(stderr, "warning: %s: skipped %d non-triangle primitive(s)\n", where.c_str(),
                     loader.skippedPrimitives);
    }
    if (loader.mesh.indices.empty()) loader.fail("no triangles to draw");
    loader.generateTangents();
    return std::move(loader.mesh);
}

void meshBounds(const Mesh& mesh, glm::vec3& lo, glm::vec3& hi) {
    if (mesh.positions.empty()) {
        lo = hi = glm::vec3(0.0f);
        return;
    }
    lo = hi = mesh.positions[0];
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

}  // namespace pbr
