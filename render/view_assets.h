// The replay page's HTML and script (render/view/view.html and *.js), compiled in by
// render/view/embed.cmake so that `scoutsim view` works from any folder.
#pragma once

namespace scout::render {

extern const char kViewHtml[];  // with <!--SCOUTSIM_DATA--> and <!--SCOUTSIM_SCRIPT-->
extern const char kViewJs[];

}  // namespace scout::render
