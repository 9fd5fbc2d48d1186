# The layering of renderer/: its modules from the bottom up, each with the modules whose headers
# it includes. This is the one place it is written down: renderer/CMakeLists.txt makes a library
# versor_<module> of each, linked (PUBLIC) to those below it that it uses, and the test
# layering.includes (cmake/check_layering.py) fails for an #include "renderer/<other>/..." in a
# module that does not list <other> here, and for a module listed here that it never includes.
# A module may use only modules before it in VERSOR_MODULES, so an arrow never runs up or
# sideways; tools/ and tests/ may include anything. renderer/CMakeLists.txt draws the graph.
set(VERSOR_MODULES core math animation sampling image denoise sequence geometry film lights integrator scene render compare
                   batch turntable farm)

set(VERSOR_MODULE_USES_core)
set(VERSOR_MODULE_USES_math core)
set(VERSOR_MODULE_USES_animation core math)
set(VERSOR_MODULE_USES_sampling math)
set(VERSOR_MODULE_USES_image core math)
set(VERSOR_MODULE_USES_denoise core math image)
set(VERSOR_MODULE_USES_sequence core image)
set(VERSOR_MODULE_USES_geometry core math animation)
set(VERSOR_MODULE_USES_film core math image geometry)
set(VERSOR_MODULE_USES_lights core math sampling)
set(VERSOR_MODULE_USES_integrator core math animation sampling image geometry lights)
set(VERSOR_MODULE_USES_scene core math animation image sequence geometry film integrator)
set(VERSOR_MODULE_USES_render core math animation sampling image denoise sequence geometry film lights integrator scene)
set(VERSOR_MODULE_USES_compare core image sequence)
set(VERSOR_MODULE_USES_batch core image sequence scene render)
set(VERSOR_MODULE_USES_turntable core math image geometry)
set(VERSOR_MODULE_USES_farm core image sequence scene render batch)

# Refuses, at configure time, a module that uses one not below it: the graph stays a layering.
set(_below)
foreach(_module IN LISTS VERSOR_MODULES)
    foreach(_used IN LISTS VERSOR_MODULE_USES_${_module})
        if(NOT _used IN_LIST _below)
            message(FATAL_ERROR "cmake/versor_modules.cmake: ${_module} uses ${_used}, which is not below it in "
                                "VERSOR_MODULES (${VERSOR_MODULES})")
        endif()
    endforeach()
    list(APPEND _below ${_module})
endforeach()
