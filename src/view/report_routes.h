#pragma once
// Private to gliders_view: registers the report routes of reports.h on the HTTP server.
#include <httplib.h>

#include "gliders/view/server.h"

namespace gliders::view {

void add_report_routes(httplib::Server& http, const ServerOptions& options);

}  // namespace gliders::view
