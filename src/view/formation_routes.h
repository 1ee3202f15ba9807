#pragma once
// Private to gliders_view: registers the formation editor's routes (formations.h).
#include <httplib.h>

#include "gliders/view/server.h"

namespace gliders::view {

void add_formation_routes(httplib::Server& http, const ServerOptions& options);

}  // namespace gliders::view
