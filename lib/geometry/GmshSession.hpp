#pragma once
// gmsh keeps global state: it is initialised once, however many parts of marea need it at
// the same time, and finalised when the last of them is done.
namespace marea {

class GmshSession {
public:
    GmshSession();
    ~GmshSession();
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;
};

} // namespace marea
