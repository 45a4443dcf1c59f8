#include "geometry/GmshSession.hpp"

#include <gmsh.h>

namespace marea {

namespace {
int openSessions = 0;
}

GmshSession::GmshSession()
{
    if (openSessions++ > 0) return;
    // No user configuration files: a case must give the same particles on every machine.
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
}

GmshSession::~GmshSession()
{
    if (--openSessions == 0) gmsh::finalize();
}

} // namespace marea
