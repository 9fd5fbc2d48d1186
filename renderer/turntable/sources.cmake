# Sources of renderer/turntable (target_sources(versor_renderer PRIVATE ...)).
