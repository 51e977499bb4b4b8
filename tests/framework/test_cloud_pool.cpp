// homesight::CloudPool: a cloud let go comes back reset but with its capacity, the pool keeps no
// more than it was asked to, and clouds may outlive it and be let go on another thread.
#include <doctest/doctest.h>
#include <pcl/point_types.h>

#include <thread>

#include "homesight/cloud_pool.h"

using namespace homesight;

TEST_CASE_TEMPLATE("a released cloud comes back empty, reset, with its capacity", Point, pcl::PointXYZRGBA,
                   pcl::Normal) {
  CloudPool<Point> pool(2);
  const Point* storage = nullptr;
  {
    auto c = pool.acquire();
    c->points.resize(1000);
    c->width = 1000;
    c->height = 1;
    c->is_dense = false;
    c->header.frame_id = "camera";
    c->sensor_origin_ = Eigen::Vector4f(1, 2, 3, 1);
    storage = c->points.data();
    CHECK(pool.idle() == 0);
  }
  CHECK(pool.idle() == 1);
  auto again = pool.acquire();
  CHECK(pool.idle() == 0);
  CHECK(again->points.empty());
  CHECK(again->points.capacity() >= 1000);
  CHECK(again->points.data() == storage);
  CHECK(again->width == 0);
  CHECK(again->height == 0);
  CHECK(again->is_dense);
  CHECK(again->header.frame_id.empty());
  CHECK(again->sensor_origin_ == Eigen::Vector4f::Zero());
}

TEST_CASE("the pool keeps at most max_kept idle clouds") {
  CloudPool<pcl::Normal> pool(2);
  { auto a = pool.acquire(), b = pool.acquire(), c = pool.acquire(); }
  CHECK(pool.idle() == 2);
}

TEST_CASE("clouds outlive their pool and may be let go on another thread") {
  std::shared_ptr<pcl::PointCloud<pcl::Normal>> survivor, other;
  {
    CloudPool<pcl::Normal> pool(1);
    survivor = pool.acquire();
    other = pool.acquire();
    std::thread([c = std::move(other)]() mutable { c.reset(); }).join();
    CHECK(pool.idle() == 1);
  }
  survivor->points.resize(10);
  survivor.reset();  // the pool is gone; its store lives on in the deleter until now
}

TEST_CASE("with Points::kept a released cloud comes back with its points, the rest reset") {
  CloudPool<pcl::Normal> pool(1, CloudPool<pcl::Normal>::Points::kept);
  {
    auto c = pool.acquire();
    c->points.resize(5);
    c->points[3].normal_x = 7.f;
    c->width = 5;
    c->height = 1;
    c->header.frame_id = "camera";
  }
  auto again = pool.acquire();
  REQUIRE(again->points.size() == 5);
  CHECK(again->points[3].normal_x == 7.f);
  CHECK(again->width == 0);
  CHECK(again->height == 0);
  CHECK(again->header.frame_id.empty());
}
