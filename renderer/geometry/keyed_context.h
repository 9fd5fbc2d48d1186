// The intersection context InstancedScene passes to every Embree query, private to the geometry
// module: Embree's own context followed by a pointer to the query's RayKey (Embree hands a
// filter function the context pointer it was given, so the filter reads it back). One pointer,
// not a copy: an opaque scene's queries pay one store for it. The sample index is read from each
// ray's own id field (RTCRay::id) instead, since the camera rays of one coherent query are
// consecutive samples of one pixel.
#pragma once

#include <cstdint>

#include <embree3/rtcore.h>

#include "renderer/geometry/hit_filter.h"

namespace versor {

struct KeyedIntersectContext {
    RTCIntersectContext embree;  // first, so a pointer to it is a pointer to the whole
    const RayKey* key;
};

/// The context of a query whose rays share `key`'s pixel and segment; `key` must outlive it.
inline KeyedIntersectContext keyedContext(const RayKey& key) {
    KeyedIntersectContext context;
    rtcInitIntersectContext(&context.embree);
    context.key = &key;
    return context;
}

/// The key of ray `i` of the N of a filter function's arguments, whose query was given a
/// KeyedIntersectContext.
inline RayKey rayKeyOf(const RTCFilterFunctionNArguments& args, unsigned i) {
    const RayKey& shared = *reinterpret_cast<const KeyedIntersectContext*>(args.context)->key;
    return {shared.pixel, RTCRayN_id(args.ray, args.N, i), shared.segment};
}

}  // namespace versor
