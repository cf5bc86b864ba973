// `pbrview brdf`: the BSDF report (directional albedo table, incidence-plane slices) and
// `pbrview brdf eval` for one pair of directions.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/command.h"
#include "cli/material_options.h"
#include "core/albedo.h"
#include "core/error.h"
#include "core/rng.h"

namespace pbr::cli {

namespace {

struct BrdfOptions {
    MaterialOptions material;
    std::string outDir;
    bool noEnergyCompensation = false;
    int samples = 16384;
    std::string wi, wo;
};

glm::vec3 parseDirection(const std::string& text, const char* flag) {
    std::stringstream parts(text);
    std::string part;
    glm::vec3 v(0.0f);
    int c = 0;
    while (std::getline(parts, part, ',')) {
        char* end = nullptr;
        float x = std::strtof(part.c_str(), &end);
        if (c >= 3 || end == part.c_str() || *end != '\0' || !std::isfinite(x))
            throw Error(std::string(flag) + " '" + text + "': expected x,y,z");
        v[c++] = x;
    }
    if (c != 3) throw Error(std::string(flag) + " '" + text + "': expected x,y,z");
    float len = glm::length(v);
    if (!(len > 1e-8f) || !std::isfinite(len))
        throw Error(std::string(flag) + " '" + text + "': the direction cannot be normalised");
    return v / len;
}

// Writes through a temporary file and a rename, so a reader never sees half a file.
void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw Error(path.string() + ": cannot write");
        out << contents;
        if (!out) throw Error(path.string() + ": write failed");
    }
    std::filesystem::rename(tmp, path);
}

const float kRoughnessColumns[] = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f,
                                   0.6f, 0.7f, 0.8f, 0.9f, 1.0f};
const float kThetaRows[] = {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 75.0f, 85.0f, 89.0f};
const float kSliceThetaI[] = {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 75.0f};

void runReport(const BrdfOptions& options) {
    Material material = options.material.resolve();
    bool compensation = !options.noEnergyCompensation;
    // Albedo table: rows theta_o, columns roughness; luminance of the RGB albedo and its error.
    std::ostringstream csv;
    csv << "theta_o_deg,roughness,albedo_r,albedo_g,albedo_b,stderr_luminance\n";
    std::printf("Directional albedo (luminance) of the BSDF, energy compensation %s, %d samples\n",
                compensation ? "on" : "off", options.samples);
    std::printf("theta_o\\rough");
    for (float r : kRoughnessColumns) std::printf(" %6.2f", r);
    std::printf("\n");
    for (float theta : kThetaRows) {
        std::printf("%9.0f deg ", theta);
        for (float r : kRoughnessColumns) {
            Material m = material;
            m.roughness = r;
            shading::BsdfParams params = shading::makeBsdfParams(m, compensation);
            AlbedoEstimate a = directionalAlbedo(
                params, directionFromTheta(theta), options.samples,
                hashSeed(static_cast<uint64_t>(theta * 100), static_cast<uint64_t>(r * 100)));
            std::printf(" %6.4f", shading::luminance(a.mean));
            csv << theta << ',' << r << ',' << a.mean.x << ',' << a.mean.y << ',' << a.mean.z << ','
                << shading::luminance(a.standardError) << '\n';
        }
        std::printf("\n");
    }
    // Incidence-plane slices: wi fixed at theta_i (azimuth 0), wo swept from -90 to 90 degrees
    // (negative = the opposite azimuth, i.e. the mirror side is positive theta_o).
    std::ostringstream slices;
    slices << "theta_i_deg,theta_o_deg,f_r,f_g,f_b\n";
    shading::BsdfParams params = shading::makeBsdfParams(material, compensation);
    for (float thetaI : kSliceThetaI) {
        glm::vec3 wi = directionFromTheta(-thetaI);
        for (int t = -89; t <= 89; ++t) {
            glm::vec3 wo = directionFromTheta(static_cast<float>(t));
            glm::vec3 f = shading::evalBsdf(params, wo, wi);
            slices << thetaI << ',' << t << ',' << f.x << ',' << f.y << ',' << f.z << '\n';
        }
    }
    if (!options.outDir.empty()) {
        std::filesystem::path dir = options.outDir;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw Error(dir.string() + ": cannot create output folder: " + ec.message());
        writeFileAtomically(dir / "albedo.csv", csv.str());
        writeFileAtomically(dir / "slices.csv", slices.str());
        std::printf("wrote %s and %s\n", (dir / "albedo.csv").c_str(),
                    (dir / "slices.csv").c_str());
    }
}

void runEval(const BrdfOptions& options) {
    Material material = options.material.resolve();
    glm::vec3 wi = parseDirection(options.wi, "--wi");
    glm::vec3 wo = parseDirection(options.wo, "--wo");
    shading::BsdfParams params = shading::makeBsdfParams(material, !options.noEnergyCompensation);
    glm::vec3 f = shading::evalBsdf(params, wo, wi);
    float pdf = shading::pdfBsdf(params, wo, wi);
    std::printf("f = %.9g %.9g %.9g\npdf = %.9g\n", f.x, f.y, f.z, pdf);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<BrdfOptions>();
    CLI::App* brdf = app.add_subcommand(
        "brdf",
        "BSDF report for a material: directional-albedo table over (theta_o, roughness) and "
        "incidence-plane slices f(theta_i, theta_o) as CSV (--out DIR writes albedo.csv and "
        "slices.csv)");
    options->material.add(*brdf, "red_plastic");
    brdf->add_option("--out", options->outDir, "folder for albedo.csv and slices.csv");
    brdf->add_option("--samples", options->samples, "Monte Carlo samples per albedo entry")
        ->check(CLI::Range(16, 1 << 24));
    brdf->add_flag("--no-energy-compensation", options->noEnergyCompensation,
                   "disable the Kulla-Conty multiple-scattering term");
    CLI::App* eval = brdf->add_subcommand(
        "eval", "print f(wi, wo) as RGB and the sampling pdf; local frame, +z is the normal");
    eval->add_option("--wi", options->wi, "incident direction x,y,z (normalised for you)")
        ->required();
    eval->add_option("--wo", options->wo, "outgoing direction x,y,z (normalised for you)")
        ->required();
    // eval takes the material flags too, after its own name.
    MaterialOptions* materialOptions = &options->material;
    eval->add_option("--material", materialOptions->material, "material preset or .json file");
    eval->add_option("--set", materialOptions->overrides, "override key=value (repeatable)");
    eval->add_flag("--no-energy-compensation", options->noEnergyCompensation,
                   "disable the Kulla-Conty multiple-scattering term");
    brdf->callback([options, brdf, eval]() {
        if (brdf->got_subcommand(eval)) return;
        runReport(*options);
    });
    eval->callback([options]() { runEval(*options); });
}

}  // namespace

PBR_REGISTER_COMMAND(brdf, 50, setup);

}  // namespace pbr::cli
