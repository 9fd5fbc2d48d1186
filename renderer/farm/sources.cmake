# Sources of renderer/farm (target_sources(versor_renderer PRIVATE ...)).
