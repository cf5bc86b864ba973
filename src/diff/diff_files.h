// diff_files.h — `pbrview diff TEST REF`: read both files, compare, print, write the heat map,
// and return the exit status (kept out of the CLI file so that tests can call it directly).
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "diff/diff_metrics.h"

namespace pbr::diff {

struct DiffFilesOptions {
    std::string testPath;
    std::string referencePath;
    std::string heatmapPath;  // empty: none
    bool json = false;
    // FLIP flavour: unset = HDR-FLIP when either file is .exr or .hdr, LDR-FLIP otherwise.
    std::optional<bool> hdrFlip;
    // PSNR's display encoding: unset = "linear" (clamp) when both files are PNG, whose values are
    // already display values, and "neutral" (pbrview's default view) for HDR files.
    std::optional<int> tonemap;
    DiffSettings settings;  // hdrFlip and tonemap are overwritten from the two fields above
};

// Returns kExitPass / kExitWarn / kExitFail, kExitSizeMismatch, or kExitUnreadable when a file
// cannot be read; prints the report (or the JSON object, also for errors) to `out` and messages
// to `err`. A heat map that cannot be written is reported on `err` and fails the run (kExitFail).
int diffFiles(const DiffFilesOptions& options, std::FILE* out, std::FILE* err);

}  // namespace pbr::diff
