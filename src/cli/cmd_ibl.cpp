// `pbrview ibl`: exports what the split-sum precompute builds (as Filament's cmgen does), for use
// in other engines. The help text below is the file format's documentation.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "core/error.h"
#include "core/ms_table.h"
#include "gl/context.h"
#include "ibl/environment_maps.h"
#include "ibl/ibl_cache.h"
#include "ibl/irradiance_sh.h"
#include "ibl/luts.h"
#include "ibl/ms_texture.h"
#include "ibl/readback.h"
#include "image/atomic_write.h"
#include "image/environment.h"
#include "image/image_io.h"

namespace pbr::cli {

namespace {

const char* const kHelp =
    "Export the split-sum IBL precompute of an environment into DIR (created if missing):\n"
    "  dfg.exr      N x N (N = 32): x = NoV = (i + 0.5) / N left to right, y = perceptual\n"
    "               roughness = j / (N - 1), 0 in the top row to 1 in the bottom row;\n"
    "               R = scale A on F0, G = bias B (Karis 2013, single scattering, F = F0 A + B),\n"
    "               B = 0, A = 1.\n"
    "  diffuse.exr  same axes: R = Burley diffuse albedo, G = subsurface (Hanrahan-Krueger-like)\n"
    "               albedo, B = sheen albedo per unit sheen colour, A = 1.\n"
    "  clearcoat.exr  x = NoV as above, y = clearcoatGloss j / (N - 1) top to bottom;\n"
    "               R = clearcoat albedo (F0 0.04 included), G = B = 0, A = 1.\n"
    "  coat_attenuation.exr  dfg.exr's axes: what a clearcoat takes from the base, as\n"
    "               albedos weighted by Schlick's Fw(LoH): R = x = int Fw(VoH)^2 f_GGX cos\n"
    "               with F = Fw (the GGX lobe's Fw-weighted albedo is F0 (bias - x) + x,\n"
    "               bias = dfg.exr's G),\n"
    "               G = int Fw(LoH) Fd_Burley cos per unit albedo; B = 0, A = 1.\n"
    "  energy.exr   32 x 32 Kulla-Conty table of the multiple-scattering term: x = NoV =\n"
    "               (i + 0.5) / 32, y = roughness j / 31 top to bottom; R = E_ss(NoV), G = E_avg.\n"
    "  specular_m<L>_<F>.exr  the GGX-prefiltered radiance cube, mip L (perceptual roughness\n"
    "               (L / (levels-1))^2, face size 128 >> L), face F in px nx py ny pz nz\n"
    "               (OpenGL order +X -X +Y -Y +Z -Z, texel row 0 = image top, the OpenGL\n"
    "               cube-map orientation).\n"
    "  irradiance_<F>.exr  the irradiance cube the renderer uses, E(n) / pi, 32 x 32 faces.\n"
    "  irradiance_moment_<F>.exr, horizon_moment_<F>.exr  the moments that give Burley's\n"
    "               diffuse lobe (shared/diffuse_moments.glsl), per pi, of the radiance's\n"
    "               Rec.709 luminance lum(L), the irradiance's faces: RGB = the world vectors\n"
    "               (x, y, z) M0(n) = int lum(L) NoL l and M_F(n) = int lum(L) NoL (1 - NoL)^5 l;\n"
    "               irradiance_moment's A = E_F(n) = int lum(L) NoL (1 - NoL)^5, horizon's A = 1.\n"
    "  sh.json      9 RGB SH coefficients (bands 0-2, Ramamoorthi & Hanrahan 2001) of E(n) / pi\n"
    "               in world space (+Y up), plus the sizes above.\n"
    "All EXR files are linear float RGBA.";

const char* const kFaceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};

// Keeps only channels listed in `keep` (others zero), alpha 1.
Image channels(const Image& image, glm::bvec3 keep, glm::ivec3 source) {
    Image out(image.width, image.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (size_t k = 0; k < image.pixels.size(); ++k)
        for (int c = 0; c < 3; ++c)
            if (keep[c]) out.pixels[k][c] = image.pixels[k][source[c]];
    return out;
}

void run(const std::string& envName, const std::string& outDir, const std::string& backendName,
         bool noCache) {
    gl::Backend backend = gl::parseBackend(backendName);
    Image equirect = loadEnvironment(envName);
    std::filesystem::path dir(outDir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw Error("--out '" + outDir + "': cannot create the directory");

    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(backend);
    gl::Texture msTexture = ibl::uploadMsTable();
    ibl::LutSettings lutSettings;
    ibl::GpuLuts luts = ibl::makeLuts(lutSettings, msTexture.id());
    std::unique_ptr<ibl::IblBaker> baker;
    auto makeBaker = [&baker]() -> const ibl::IblBaker& {
        baker = std::make_unique<ibl::IblBaker>();
        return *baker;
    };
    ibl::IblSettings settings;
    ibl::EnvironmentMaps maps =
        ibl::bakeThroughCache(noCache ? ibl::iblCacheOff() : ibl::iblCacheFromEnvironment(),
                              makeBaker, equirect, settings);

    Image dfg = ibl::readTexture2D(luts.dfg.id(), 0);
    Image coat = ibl::readTexture2D(luts.coat.id(), 0);
    saveExr(channels(dfg, {true, true, false}, {0, 1, 0}), dir / "dfg.exr");
    Image diffuse = channels(dfg, {true, true, false}, {2, 3, 0});
    for (size_t k = 0; k < diffuse.pixels.size(); ++k) diffuse.pixels[k].z = coat.pixels[k].x;
    saveExr(diffuse, dir / "diffuse.exr");
    saveExr(channels(coat, {true, false, false}, {1, 0, 0}), dir / "clearcoat.exr");
    saveExr(channels(coat, {true, true, false}, {2, 3, 0}), dir / "coat_attenuation.exr");

    const MsTable& table = msTable();
    Image energy(shading::MS_TABLE_SIZE, shading::MS_TABLE_SIZE, glm::vec4(0, 0, 0, 1));
    for (size_t k = 0; k < energy.pixels.size(); ++k)
        // The table keeps losses (1 - E, 1 - E_avg, energy.glsl); the file holds E and E_avg.
        energy.pixels[k] =
            glm::vec4(1.0f - table.texels[k].x, 1.0f - table.texels[k].y, 0.0f, 1.0f);
    saveExr(energy, dir / "energy.exr");

    for (int level = 0; level < maps.prefilterLevels; ++level)
        for (int face = 0; face < 6; ++face)
            saveExr(ibl::readCubeFace(maps.prefiltered.id(), face, level),
                    dir / ("specular_m" + std::to_string(level) + "_" + kFaceNames[face] + ".exr"));
    for (int face = 0; face < 6; ++face)
        saveExr(ibl::readCubeFace(maps.irradiance.id(), face, 0),
                dir / (std::string("irradiance_") + kFaceNames[face] + ".exr"));
    const char* const momentNames[2] = {"irradiance_moment_", "horizon_moment_"};
    for (int k = 0; k < 2; ++k)
        for (int face = 0; face < 6; ++face)
            saveExr(ibl::readCubeFace(maps.diffuseMoments[k].id(), face, 0),
                    dir / (std::string(momentNames[k]) + kFaceNames[face] + ".exr"));

    ibl::ShCoefficients sh = ibl::computeIrradianceSh(equirect);
    nlohmann::json json;
    json["environment"] = envName;
    json["environmentSize"] = {equirect.width, equirect.height};
    json["irradianceSh"] = nlohmann::json::array();
    for (const glm::vec3& c : sh) json["irradianceSh"].push_back({c.x, c.y, c.z});
    json["irradianceShNote"] =
        "E(n)/pi = sum_k c_k Y_k(n), real SH order (0,0) (1,-1) (1,0) (1,1) (2,-2) (2,-1) (2,0) "
        "(2,1) (2,2), Y_1,-1 = 0.488603 y, Y_10 = 0.488603 z, Y_11 = 0.488603 x, world +Y up";
    json["dfgSize"] = luts.size;
    json["specularFaceSize"] = maps.prefilterSize;
    json["specularLevels"] = maps.prefilterLevels;
    json["irradianceFaceSize"] = maps.irradianceSize;
    std::string text = json.dump(2) + "\n";
    detail::atomicWrite(dir / "sh.json", [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw Error(tmp.string() + ": write failed");
    });
    std::printf(
        "pbrview ibl: %s (%dx%d) -> %s: dfg.exr diffuse.exr clearcoat.exr coat_attenuation.exr "
        "energy.exr, "
        "%d x 6 specular faces, 6 irradiance faces, 2 x 6 diffuse moment faces, sh.json\n",
        envName.c_str(), equirect.width, equirect.height, outDir.c_str(), maps.prefilterLevels);
}

void setup(CLI::App& app) {
    auto env = std::make_shared<std::string>("studio");
    auto out = std::make_shared<std::string>();
    auto backend = std::make_shared<std::string>("osmesa");
    CLI::App* cmd = app.add_subcommand("ibl", kHelp);
    cmd->add_option("--env", *env,
                    "environment name in assets/env/ or a .hdr/.exr file (default studio)");
    cmd->add_option("--out", *out, "output directory")->required();
    cmd->add_option("--backend", *backend, "osmesa (default) | egl");
    auto noCache = std::make_shared<bool>(false);
    cmd->add_flag("--no-cache", *noCache, kNoCacheHelp);
    cmd->callback([env, out, backend, noCache] { run(*env, *out, *backend, *noCache); });
}

}  // namespace

PBR_REGISTER_COMMAND(ibl, 30, setup);

}  // namespace pbr::cli
