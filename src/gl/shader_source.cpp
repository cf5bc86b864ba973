#include "gl/shader_source.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"

namespace pbr::gl {

namespace {

// Deeper than any sane include chain; stops runaway recursion through unguarded files.
constexpr int kMaxIncludeDepth = 32;

std::string displayName(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path relative = std::filesystem::relative(path, shadersDir(), ec);
    if (!ec && !relative.empty() && relative.native().rfind("..", 0) != 0) return relative.string();
    return path.string();
}

struct Assembler {
    ShaderSource source;
    std::vector<std::filesystem::path> stack;

    void append(const std::filesystem::path& path, const std::string& includedFrom) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error(includedFrom + "cannot open shader file " + path.string(), 1);
        for (const auto& open : stack)
            if (std::filesystem::equivalent(open, path))
                throw Error(includedFrom + "include cycle through " + displayName(path), 1);
        if (static_cast<int>(stack.size()) >= kMaxIncludeDepth)
            throw Error(includedFrom + "includes nested deeper than 32", 1);
        stack.push_back(path);
        const int id = static_cast<int>(source.files.size());
        const std::string name = displayName(path);
        source.files.push_back(name);
        source.text += "#line 1 " + std::to_string(id) + "\n";
        static const std::regex includeLine(R"(^\s*#\s*include\s*"([^"]+)\"\s*(//.*)?$)");
        static const std::regex versionLine(R"(^\s*#\s*version\b.*)");
        std::string line;
        int lineNumber = 0;
        while (std::getline(in, line)) {
            ++lineNumber;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            std::smatch match;
            const std::string where = name + ":" + std::to_string(lineNumber) + ": ";
            if (std::regex_match(line, match, includeLine)) {
                append(path.parent_path() / match[1].str(), where);
                // GLSL 4.50 sec. 3.3: after `#line L S` the next line is line L of string S.
                source.text +=
                    "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(id) + "\n";
                continue;
            }
            if (std::regex_match(line, versionLine))
                throw Error(where + "has #version; the loader writes it (#version 450 core)", 1);
            source.text += line;
            source.text += '\n';
        }
        stack.pop_back();
    }
};

}  // namespace

ShaderSource loadShaderSource(const std::filesystem::path& path,
                              const std::vector<std::string>& defines) {
    std::filesystem::path full = path.is_absolute() ? path : shadersDir() / path;
    Assembler assembler;
    assembler.source.text = "#version 450 core\n";
    for (const std::string& define : defines) assembler.source.text += "#define " + define + "\n";
    assembler.append(full.lexically_normal(), "");
    return assembler.source;
}

std::string rewriteShaderLog(const std::string& log, const std::vector<std::string>& files) {
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ...".
    static const std::regex mesa(R"((\d+):(\d+)\((\d+)\))");
    static const std::regex nvidia(R"((\d+)\((\d+)\) :)");
    auto name = [&](const std::string& id) {
        size_t i = std::stoul(id);
        return i < files.size() ? files[i] : "string " + id;
    };
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa) && m.position(0) <= 2) {
            line = m.prefix().str() + name(m[1]) + ":" + m[2].str() + "(" + m[3].str() + ")" +
                   m.suffix().str();
        } else if (std::regex_search(line, m, nvidia) && m.position(0) <= 2) {
            line = m.prefix().str() + name(m[1]) + ":" + m[2].str() + ":" + m.suffix().str();
        }
        out += line + "\n";
    }
    return out;
}

}  // namespace pbr::gl
