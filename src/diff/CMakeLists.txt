# pbr_diff: image comparison for `pbrview diff` — RMSE, PSNR, relMAE, max error, LDR-/HDR-FLIP
# and the FLIP heat map; diff_files.cpp is the whole `pbrview diff` run (read, compare, report,
# heat map, exit status).
add_library(pbr_diff STATIC
    diff_files.cpp
    diff_metrics.cpp
    diff_report.cpp
    flip.cpp
    flip_color.cpp
    flip_filter.cpp
    heatmap.cpp
    magma.cpp
    side_by_side.cpp)
target_link_libraries(pbr_diff PUBLIC pbr_core pbr_image)
target_compile_options(pbr_diff PRIVATE ${PBR_SHARED_WARNINGS})
