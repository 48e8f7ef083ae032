# The replay page's JavaScript (replay_assets.h): three.js and uPlot from
# npm, pinned by package.json and package-lock.json here, installed with
# `npm ci` into the build tree (web/node_modules, kept between builds) and
# compiled into `motive` with web/scene.js, replay.js, live.js and their .css.  Without npm, motive
# builds without them and `--replay` says so.
set(_web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(_web_bin ${PROJECT_BINARY_DIR}/web)
find_program(MOTIVE_NPM npm)
if(MOTIVE_NPM)
  file(MAKE_DIRECTORY ${_web_bin})
  set(_three ${_web_bin}/node_modules/three/build/three.module.min.js)
  set(_uplot ${_web_bin}/node_modules/uplot/dist/uPlot.iife.min.js)
  set(_uplot_css ${_web_bin}/node_modules/uplot/dist/uPlot.min.css)
  add_custom_command(OUTPUT ${_three} ${_uplot} ${_uplot_css}
    COMMAND ${CMAKE_COMMAND} -E copy ${_web_src}/package.json ${_web_src}/package-lock.json ${_web_bin}
    COMMAND ${MOTIVE_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${_three} ${_uplot} ${_uplot_css}
    WORKING_DIRECTORY ${_web_bin}
    DEPENDS ${_web_src}/package.json ${_web_src}/package-lock.json
    COMMENT "npm ci: three.js and uPlot for the replay page")
  target_sources(motive PRIVATE ${_three} ${_uplot} ${_uplot_css})
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/replay_assets.cpp PROPERTIES
    OBJECT_DEPENDS "${_three};${_uplot};${_uplot_css};${_web_src}/replay.js;${_web_src}/replay.css;${_web_src}/scene.js;${_web_src}/live.js;${_web_src}/live.css"
    COMPILE_DEFINITIONS "MOTIVE_REPLAY_ASSETS=1;MOTIVE_THREE_JS=\"${_three}\";MOTIVE_UPLOT_JS=\"${_uplot}\";MOTIVE_UPLOT_CSS=\"${_uplot_css}\";MOTIVE_VIEWER_JS=\"${_web_src}/replay.js\";MOTIVE_VIEWER_CSS=\"${_web_src}/replay.css\";MOTIVE_SCENE_JS=\"${_web_src}/scene.js\";MOTIVE_LIVE_JS=\"${_web_src}/live.js\";MOTIVE_LIVE_CSS=\"${_web_src}/live.css\"")
else()
  message(STATUS "npm not found: motive is built without the --replay page's scripts")
endif()
