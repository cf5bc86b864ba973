// Writes the small images the `pbrview diff` CLI tests compare (tests/diff/CMakeLists.txt):
// a.exr, a_copy.exr (identical), b.exr (red +0.05: relMAE 0.0333), small.exr (other size),
// broken.png (not an image).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/image_io.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
        return 2;
    }
    std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    pbr::Image a(16, 16, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    pbr::Image b = a;
    for (glm::vec4& p : b.pixels) p.x = 0.55f;
    pbr::saveExr(a, dir / "a.exr");
    pbr::saveExr(a, dir / "a_copy.exr");
    pbr::saveExr(b, dir / "b.exr");
    pbr::saveExr(pbr::Image(8, 8, glm::vec4(0.5f)), dir / "small.exr");
    std::ofstream(dir / "broken.png") << "not a png";
    return 0;
}
