# The course site (scripts/build-site.sh, mkdocs --strict) builds without a warning into WORK,
# with a page for every chapter there is, the formulas left for KaTeX in arithmatex's spans,
# and KaTeX itself in the site: every script and style sheet comes from the site, none from
# another host.
# -DSCRIPT=scripts/build-site.sh -DCHAPTERS=chapters -DWORK=folder -DWEB_SITE=build-web/site
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env SKIP_DEPS=1 bash "${SCRIPT}" "${WORK}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "build-site.sh failed (${status}):\n${out}${err}")
endif()
if("${out}${err}" MATCHES "WARNING")
    message(FATAL_ERROR "build-site.sh warned:\n${out}${err}")
endif()

foreach(page index.html glossary/index.html performance/index.html
        adding_a_chapter/index.html)
    if(NOT EXISTS "${WORK}/${page}")
        message(FATAL_ERROR "the site has no ${page}")
    endif()
endforeach()
file(GLOB chapters RELATIVE "${CHAPTERS}" "${CHAPTERS}/[0-9][0-9]_*")
list(LENGTH chapters count)
if(count LESS 8)
    message(FATAL_ERROR "found ${count} chapters in ${CHAPTERS}, expected at least 8")
endif()
file(READ "${WORK}/index.html" home)
foreach(chapter IN LISTS chapters)
    if(NOT EXISTS "${WORK}/${chapter}/index.html")
        message(FATAL_ERROR "the site has no page for chapter ${chapter} (docs/${chapter}.md)")
    endif()
    if(NOT home MATCHES "href=\"${chapter}/\"")
        message(FATAL_ERROR "the home page's menu does not link ${chapter}/")
    endif()
endforeach()

# Chapter 05's page: inline and display formulas in arithmatex's markup, and the scripts that
# typeset them, from the site's own assets/katex/.
file(READ "${WORK}/05_wave_normals/index.html" page)
foreach(markup [[<span class="arithmatex">\(]] [[<div class="arithmatex">\[]]
        [[src="../assets/katex/katex.min.js"]] [[src="../assets/katex/auto-render.js"]]
        [[src="../assets/katex/katex-init.js"]] [[href="../assets/katex/katex.min.css"]])
    string(FIND "${page}" "${markup}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "05_wave_normals/index.html has no ${markup}")
    endif()
endforeach()
foreach(file katex.min.js katex.min.css auto-render.js katex-init.js
        fonts/KaTeX_Main-Regular.woff2 fonts/KaTeX_Math-Italic.woff2)
    if(NOT EXISTS "${WORK}/assets/katex/${file}")
        message(FATAL_ERROR "the site has no assets/katex/${file}")
    endif()
endforeach()
# Each chapter's page opens with the chapter itself, where the browser build has it
# (build-web/site/chNN.html: scripts/build-site.sh builds it when emcc is there), else says
# it does not run there.
foreach(chapter IN LISTS chapters)
    string(SUBSTRING "${chapter}" 0 2 nn)
    file(READ "${WORK}/${chapter}/index.html" page)
    if(EXISTS "${WEB_SITE}/ch${nn}.html")
        string(FIND "${page}" "<iframe src=\"../live/ch${nn}.html?" at)
        if(at EQUAL -1 OR NOT EXISTS "${WORK}/live/ch${nn}.html")
            message(FATAL_ERROR "${chapter}'s page does not open with live/ch${nn}.html")
        endif()
    else()
        string(FIND "${page}" "does not run in the browser of this build" at)
        if(at EQUAL -1)
            message(FATAL_ERROR "${chapter}'s page neither runs it nor says it does not")
        endif()
    endif()
endforeach()
file(GLOB_RECURSE html "${WORK}/*.html")
foreach(file IN LISTS html)
    file(READ "${file}" text)
    if(text MATCHES "<(script|link)[^>]*(src|href)=\"(https?:)?//")
        message(FATAL_ERROR "${file} loads a script or style sheet from another host: "
            "${CMAKE_MATCH_0}")
    endif()
endforeach()
message(STATUS "the site has ${count} chapter pages, its formulas and KaTeX")
