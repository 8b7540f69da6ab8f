# Each library exports only its own headers (docs/architecture.md, "Include folders"): links to
# them under ${PROJECT_BINARY_DIR}/include/<target>/, spelled from the project root
# ("common/io/curve.h"), are the target's include folder. The project root itself is on no
# include path, so a source compiles only against the headers of what its target links; the
# direction between layers is the link graph (scripts/check_layering.sh checks it on the sources
# as well).
#
#   psm_export_headers(<target> <PUBLIC|PRIVATE|INTERFACE> [<folder>...] [FILES <header>...]
#                      [EXCLUDE <header>...])
#
# folders and headers relative to the project root; every *.h of each folder, plus FILES, minus
# EXCLUDE (headers another library exports).
function(psm_export_headers target scope)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "FILES;EXCLUDE")
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  file(REMOVE_RECURSE ${root})
  set(headers ${arg_FILES})
  foreach(folder IN LISTS arg_UNPARSED_ARGUMENTS)
    file(GLOB found CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/${folder}/*.h)
    list(APPEND headers ${found})
  endforeach()
  if(arg_EXCLUDE)
    list(REMOVE_ITEM headers ${arg_EXCLUDE})
  endif()
  if(NOT headers)
    message(FATAL_ERROR "psm_export_headers(${target}): no headers in ${arg_UNPARSED_ARGUMENTS} ${arg_FILES}")
  endif()
  foreach(header IN LISTS headers)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${header})
      message(FATAL_ERROR "psm_export_headers(${target}): ${header} does not exist")
    endif()
    get_filename_component(dir ${header} DIRECTORY)
    file(MAKE_DIRECTORY ${root}/${dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${header} ${root}/${header} SYMBOLIC)
  endforeach()
  target_include_directories(${target} ${scope} ${root})
endfunction()
