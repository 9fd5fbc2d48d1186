# Sources of renderer/batch (target_sources(versor_renderer PRIVATE ...)).
