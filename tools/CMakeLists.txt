# Developer tools. tools/compare: the Mesa cross-check (fixpipe-compare, the scene runners, the
# framebuffer capture library).
add_subdirectory(compare)
