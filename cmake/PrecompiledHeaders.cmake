# Vulkan-Hpp (renderer/gpu/vulkan.hpp) is the heaviest header of the project: about 4 s to parse,
# once per translation unit. It is precompiled once, by glint_gpu, and every target that links
# glint_gpu reuses that one precompiled header. (Before, a PUBLIC precompiled header built a
# copy for each of the 16 consumers: about 25 s of compile time and 240 MB of disk each.)
# Targets with their own compile options, and targets that do not use the gpu library (the
# header costs about 1.5 s to load), parse their headers themselves.

# The targets that `target` links, directly or through other targets of the project.
function(glint_linked_targets target result)
  set(pending ${target})
  set(seen)
  while(pending)
    list(POP_FRONT pending current)
    if(NOT TARGET ${current} OR current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(direct ${current} LINK_LIBRARIES)
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    foreach(library IN LISTS direct interface)
      if(library AND NOT library MATCHES "^\\$<")
        list(APPEND pending ${library})
      endif()
    endforeach()
  endwhile()
  set(${result} ${seen} PARENT_SCOPE)
endfunction()

# Lets every C++ library and executable under `directory` that links glint_gpu reuse its
# precompiled Vulkan-Hpp.
function(glint_reuse_vulkan_precompiled_header directory)
  get_property(targets DIRECTORY "${directory}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(options ${target} COMPILE_OPTIONS)
    if(NOT type MATCHES "^(STATIC_LIBRARY|EXECUTABLE)$" OR options OR target STREQUAL glint_gpu)
      continue()
    endif()
    glint_linked_targets(${target} linked)
    if(glint_gpu IN_LIST linked)
      target_precompile_headers(${target} REUSE_FROM glint_gpu)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY "${directory}" PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    glint_reuse_vulkan_precompiled_header("${subdirectory}")
  endforeach()
endfunction()
