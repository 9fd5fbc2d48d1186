# The Versor library: one static library per module, versor_<module>, linked (PUBLIC) to the
# modules below it that it uses. The layering is declared once, in cmake/versor_modules.cmake;
# the test layering.includes holds every #include "renderer/..." to it. Bottom to top, each
# module with the modules it uses:
#
#   core        -                                    errors, input files, JSON, processes
#   math        core                                 vectors, matrices, quaternions
#   animation   core math                            tracks, spins, animated transforms
#   sampling    math                                 Sobol, hashing, warps
#   image       core math                            images, EXR and PNG files, textures
#   denoise     core math image                      the NFOR denoiser
#   sequence    core image                           frame lists, output patterns, resume
#   geometry    core math animation                  meshes, OBJ, Embree scenes, rays
#   film        core math image geometry             per-pixel accumulation, AOVs
#   lights      core math sampling                   lights and their sampling
#   integrator  core math animation sampling image geometry lights     camera, BSDFs, path tracer
#   scene       core math animation image sequence geometry film integrator   scene files
#   render      core math animation sampling image denoise sequence geometry film lights integrator scene
#   compare     core image sequence                  `versor compare`
#   batch       core image sequence scene render     `versor batch`
#   turntable   core math image geometry             `versor turntable`
#   farm        core image sequence scene render batch                 `versor farm`
#
# compare, batch and turntable stand side by side, the farm over the batch; none includes a
# sibling (the JSON field reader and the process runner the farm shares with the batch and the
# turntable are core's). Each module lists its own sources and the packages it uses itself in
# renderer/<module>/sources.cmake; what a module links reaches the modules above it.
include(${PROJECT_SOURCE_DIR}/cmake/versor_modules.cmake)

foreach(module IN LISTS VERSOR_MODULES)
    add_library(versor_${module} STATIC)
    # A module of headers alone (sampling) is an empty archive; the language is not guessed.
    set_target_properties(versor_${module} PROPERTIES LINKER_LANGUAGE CXX)
    foreach(used IN LISTS VERSOR_MODULE_USES_${module})
        target_link_libraries(versor_${module} PUBLIC versor_${used})
    endforeach()
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/sources.cmake)
endforeach()
target_include_directories(versor_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)

configure_file(core/version.h.in ${PROJECT_BINARY_DIR}/generated/renderer/core/version.h @ONLY)
set(git_revision_header ${PROJECT_BINARY_DIR}/generated/renderer/core/git_revision.h)
add_custom_target(versor_git_revision
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_revision_header}
            -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
    BYPRODUCTS ${git_revision_header}
    COMMENT "Recording the git revision")
add_dependencies(versor_core versor_git_revision)

# Every module, for the executables and tests that use the library as a whole.
add_library(versor_renderer INTERFACE)
foreach(module IN LISTS VERSOR_MODULES)
    target_link_libraries(versor_renderer INTERFACE versor_${module})
endforeach()
