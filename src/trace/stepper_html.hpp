// The HTML stepper page (src/trace/stepper_template.html), compiled into the library by
// src/CMakeLists.txt; the writer puts the trace's JSON in place of __FIXPIPE_TRACE_JSON__.
#pragma once

#include <string_view>

namespace fixpipe::trace {
extern const std::string_view kStepperTemplate;
}
