// The orbit camera's projections (issue 16, item 13): perspective and orthographic agree on the
// target's plane, rays go back through the pixels they come from.
#include "render/math/camera.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

using namespace mw::render;

TEST_CASE("screenRay and project are inverse, in both projections") {
  for (bool ortho : {false, true}) {
    Camera cam;
    cam.setViewport(1200, 800);
    cam.fitToBounds({-60, -40, 0}, {60, 40, 50});
    cam.setOrthographic(ortho);
    INFO("orthographic " << ortho);
    for (const glm::vec3& w : {glm::vec3(0, 0, 0), glm::vec3(50, -30, 20), glm::vec3(-40, 35, 48)}) {
      const glm::vec3 p = cam.project(w);
      CHECK((p.z > -1.0f && p.z < 1.0f)); // in front, inside the clip range
      const Ray r = cam.screenRay(p.x, p.y);
      // The ray passes through w.
      const float t = glm::dot(w - r.origin, r.dir);
      CHECK(t > 0.0f);
      CHECK(glm::length(r.at(t) - w) < 0.1f); // mm
    }
    // One pixel is as wide at the target in both (the orthographic view keeps the framing).
    CHECK(cam.pixelSizeAt(cam.target()) == Approx(cam.pixelSizeAtTarget()));
  }
}

TEST_CASE("orthographic: parallel rays, sizes independent of depth, zoom scales the view") {
  Camera cam;
  cam.setViewport(1000, 1000);
  cam.fitToBounds({-50, -50, -50}, {50, 50, 50});
  cam.setAngles(glm::radians(-90.0f), 0.0f); // front
  cam.setOrthographic(true);
  const Ray a = cam.screenRay(10, 10), b = cam.screenRay(990, 500);
  CHECK(glm::dot(a.dir, b.dir) == Approx(1.0f));
  CHECK(glm::dot(a.dir, cam.forward()) == Approx(1.0f));
  // A 10 mm edge is as long on screen near and far.
  const float nearLen = glm::length(glm::vec2(cam.project({0, -40, 0}) - cam.project({10, -40, 0})));
  const float farLen = glm::length(glm::vec2(cam.project({0, 40, 0}) - cam.project({10, 40, 0})));
  CHECK(nearLen == Approx(farLen).epsilon(1e-4));
  cam.setOrthographic(false);
  const float pNear = glm::length(glm::vec2(cam.project({0, -40, 0}) - cam.project({10, -40, 0})));
  const float pFar = glm::length(glm::vec2(cam.project({0, 40, 0}) - cam.project({10, 40, 0})));
  CHECK(pNear > pFar * 1.05f); // perspective: nearer is bigger
  cam.setOrthographic(true);
  const float before = cam.pixelSizeAtTarget();
  cam.zoom(2.0f);
  CHECK(cam.pixelSizeAtTarget() < before);
  // Zoomed in close, the parts in front of the target are still inside the clip range.
  cam.setDistance(6.0f);
  CHECK(cam.project({0, -49, 0}).z > -1.0f);
}
