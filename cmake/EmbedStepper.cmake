# cmake -DINPUT=file -DOUTPUT=file.cpp -P EmbedStepper.cmake
# Writes a C++ file defining fixpipe::trace::kStepperTemplate with the bytes of INPUT.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REGEX REPLACE "(([^,]*,){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by cmake/EmbedStepper.cmake; do not edit.\n"
  "#include \"trace/stepper_html.hpp\"\n\n"
  "namespace fixpipe::trace {\nnamespace {\nconstexpr char kBytes[] = {\n${bytes}\n'\\0'};\n}\n"
  "const std::string_view kStepperTemplate{kBytes, ${size}};\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
