// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the solver: small meshes (an icosphere, cut open or not, with points
// moved by the fuzzer's bytes), several targets, weights and stiffnesses from the bytes. The
// solver must either blend or throw springblend::Error: never crash, hang or return non-finite
// coordinates.
//
//   build-fuzz/bin/springblend_fuzz -max_total_time=60
#include "FuzzBytes.h"
#include "TestShapes.h"

#include "springblend/blend/SpringBlender.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

using springblend_fuzz::Bytes;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  Bytes bytes{ data, size };
  springblend_test::Surface sphere = springblend_test::MakeSphere(bytes.Choice(2));
  const int shapes = 2 + bytes.Choice(2);
  if (bytes.Choice(4) == 0)
  {
    sphere.Triangles.conservativeResize(sphere.Triangles.rows() - 1, 3); // open
  }
  std::vector<springblend::Points> points(shapes, sphere.Points);
  for (int k = 1; k < shapes; ++k)
  {
    const double scale = bytes.Next(0.3, 2.0);
    for (Eigen::Index i = 0; i < points[k].rows(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        points[k](i, c) = scale * points[k](i, c) + bytes.Next(-0.2, 0.2);
      }
    }
  }
  if (bytes.OneIn(3))
  {
    // The source moved too: a few points set anywhere or onto other points (folds, touching
    // and crossing parts, degenerate triangles), which the screen before TetGen's constrained
    // mode must refuse or send to its detection mode, never to a crash.
    const int count = static_cast<int>(points[0].rows());
    for (int moved = 1 + bytes.Choice(4); moved > 0; --moved)
    {
      const int p = bytes.Choice(count);
      if (bytes.OneIn(2))
      {
        points[0].row(p) = points[0].row(bytes.Choice(count));
      }
      else
      {
        for (int c = 0; c < 3; ++c)
        {
          points[0](p, c) = bytes.Next(-1.5, 1.5);
        }
      }
    }
  }
  springblend::BuildOptions build;
  build.Mode = static_cast<springblend::NetworkMode>(bytes.Choice(3));
  build.Stiffness.Bending = bytes.Next(0.0, 1.0);
  build.Tetrahedralization.RadiusEdgeRatio = bytes.Next(1.2, 3.0);
  std::vector<double> weights(shapes);
  double sum = 0.0;
  for (int k = 1; k < shapes; ++k)
  {
    weights[k] = bytes.Next(-1.0, 2.0);
    sum += weights[k];
  }
  weights[0] = bytes.Choice(8) == 0 ? 0.5 : 1.0 - sum; // sometimes not summing to 1
  springblend::EquilibriumOptions options;
  options.MaxIterations = 30;
  try
  {
    springblend::SpringBlender blender;
    blender.Build(points, sphere.Triangles, build);
    const springblend::BlendResult result = blender.Blend(weights, options);
    if (!result.Coordinates.allFinite())
    {
      std::abort(); // a blend must never come back with NaN or infinite points
    }
  }
  catch (const springblend::Error&)
  {
    // refusing bad input with a message is the right answer
  }
  return 0;
}
