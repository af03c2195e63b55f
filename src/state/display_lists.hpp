// Display lists (GL 1.5 section 5.4): each list is the sequence of commands compiled into it,
// kept as calls with their arguments copied at compile time, replayed in order by glCallList.
#pragma once

#include <GL/gl.h>

#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace fixpipe {

struct DisplayList {
    std::vector<std::function<void()>> commands;
};

struct DisplayListState {
    std::map<GLuint, std::shared_ptr<DisplayList>> lists;  // defined lists (an empty one included)
    std::shared_ptr<DisplayList> building;                 // the list glNewList opened, or null
    GLuint building_name = 0;
    bool execute = false;  // GL_COMPILE_AND_EXECUTE: run commands while compiling them
    int replay_depth = 0;  // glCallList nesting; commands replayed from a list are not re-recorded
    GLuint base = 0;       // glListBase
};

}  // namespace fixpipe
