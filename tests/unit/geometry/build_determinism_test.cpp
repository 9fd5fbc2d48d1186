// Same scene, same rays => same hits, whatever the number of threads Embree builds the BVHs
// with: the renderer promises bit-identical images for any thread count, and a BVH that depended
// on the build's scheduling would break ties between triangles (shared edges, coplanar overlaps)
// differently from run to run.
#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/geometry/instanced_scene.h"
#include "renderer/geometry/shapes.h"

namespace versor {
namespace {

// A soup of random triangles, many overlapping, dense enough for Embree to split the build into
// parallel tasks.
TriangleMesh triangleSoup(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> centre(-1, 1), offset(-0.05f, 0.05f);
    TriangleMesh mesh;
    mesh.name = "soup";
    for (int i = 0; i < count; ++i) {
        const Vec3f c{centre(rng), centre(rng), centre(rng)};
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (int k = 0; k < 3; ++k) mesh.positions.push_back(c + Vec3f{offset(rng), offset(rng), offset(rng)});
        mesh.triangles.push_back({first, first + 1, first + 2});
    }
    return mesh;
}

struct Record {
    float t;
    float b1, b2;
    std::uint32_t instance, primitive;
    bool hit;
    // Bitwise on the floats: equal values are not enough, the image must be identical.
    friend bool operator==(const Record& a, const Record& b) {
        return std::bit_cast<std::uint32_t>(a.t) == std::bit_cast<std::uint32_t>(b.t) &&
               std::bit_cast<std::uint32_t>(a.b1) == std::bit_cast<std::uint32_t>(b.b1) &&
               std::bit_cast<std::uint32_t>(a.b2) == std::bit_cast<std::uint32_t>(b.b2) && a.instance == b.instance &&
               a.primitive == b.primitive && a.hit == b.hit;
    }
};

Record record(const std::optional<Hit>& hit) {
    if (!hit) return {};
    return {hit->t, hit->barycentrics.x, hit->barycentrics.y, static_cast<std::uint32_t>(hit->instance), hit->primitive,
            true};
}

std::vector<Record> traceWith(int threads) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    std::vector<Record> records;
    arena.execute([&] {
        Device device;
        InstancedScene scene(device);
        const PrototypeId soup = scene.addPrototype(triangleSoup(40000, 42));
        const PrototypeId sphere = scene.addPrototype(makeSphere());
        for (int i = 0; i < 200; ++i) {
            const double x = (i % 20) * 1.5 - 15, z = (i / 20) * 1.5 - 7.5;
            scene.addInstance(i % 3 ? sphere : soup, Mat4::affine(Mat3::identity(), {x, 0, z}), "i");
        }
        scene.commit();
        std::mt19937 rng(9);
        std::uniform_real_distribution<float> u(-16, 16);
        for (int i = 0; i < 20000; ++i) {
            const Vec3f origin{u(rng), 10, u(rng)};
            const Vec3f target{u(rng) * 0.9f, u(rng) * 0.05f, u(rng) * 0.5f};
            Record r{};
            if (const auto hit = scene.intersect({origin, target - origin}, 0, 10)) {
                r = {hit->t,
                     hit->barycentrics.x,
                     hit->barycentrics.y,
                     static_cast<std::uint32_t>(hit->instance),
                     hit->primitive,
                     true};
            }
            records.push_back(r);
        }
    });
    return records;
}

TEST(InstancedScene, HitsAreIdenticalWhateverTheBuildThreadCount) {
    const std::vector<Record> serial = traceWith(1);
    const std::vector<Record> parallel = traceWith(8);
    ASSERT_EQ(serial.size(), parallel.size());
    int hits = 0, differences = 0;
    for (std::size_t i = 0; i < serial.size(); ++i) {
        hits += serial[i].hit;
        differences += !(serial[i] == parallel[i]);
    }
    EXPECT_GT(hits, 5000);
    EXPECT_EQ(differences, 0);
}

TEST(InstancedScene, ConcurrentQueriesMatchSerialOnes) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId sphere = scene.addPrototype(makeSphere());
    for (int i = 0; i < 50; ++i)
        scene.addInstance(sphere, Mat4::affine(Mat3::identity(), {(i % 10) * 2.5 - 12, 0, (i / 10) * 2.5 - 6}), "s");
    scene.commit();
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-14, 14);
    std::vector<Ray> rays;
    for (int i = 0; i < 20000; ++i) rays.push_back({{u(rng), 8, u(rng)}, {u(rng) * 0.05f, -1, u(rng) * 0.05f}});
    std::vector<Record> serial, parallel(rays.size());
    std::vector<char> serialOccluded, parallelOccluded(rays.size());
    for (const Ray& r : rays) {
        serial.push_back(record(scene.intersect(r, 0, 100)));
        serialOccluded.push_back(scene.occluded(r.origin, r.direction, 100));
    }
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, 8);
    tbb::parallel_for(std::size_t(0), rays.size(), [&](std::size_t i) {
        parallel[i] = record(scene.intersect(rays[i], 0, 100));
        parallelOccluded[i] = scene.occluded(rays[i].origin, rays[i].direction, 100);
    });
    int hits = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        hits += serial[i].hit;
        EXPECT_TRUE(serial[i] == parallel[i]) << "ray " << i;
        EXPECT_EQ(serialOccluded[i], parallelOccluded[i]) << "ray " << i;
    }
    EXPECT_GT(hits, 3000);
}

}  // namespace
}  // namespace versor
