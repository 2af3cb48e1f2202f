// SPDX-License-Identifier: BSD-3-Clause
#include "TestShapes.h"

#include "springblend/network/Tetrahedralize.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace springblend_test
{

Surface MakeSphere(int subdivisions, double radius)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<Eigen::Vector3i> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& p : v)
  {
    p.normalize();
  }
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b)
    {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end())
      {
        return it->second;
      }
      v.push_back((v[a] + v[b]).normalized());
      midpoints[key] = static_cast<int>(v.size() - 1);
      return static_cast<int>(v.size() - 1);
    };
    std::vector<Eigen::Vector3i> refined;
    for (const auto& tri : f)
    {
      const int a = midpoint(tri[0], tri[1]);
      const int b = midpoint(tri[1], tri[2]);
      const int c = midpoint(tri[2], tri[0]);
      refined.push_back({ tri[0], a, c });
      refined.push_back({ tri[1], b, a });
      refined.push_back({ tri[2], c, b });
      refined.push_back({ a, b, c });
    }
    f = refined;
  }
  Surface surface;
  surface.Points.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
  {
    surface.Points.row(static_cast<Eigen::Index>(i)) = radius * v[i].transpose();
  }
  surface.Triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
  {
    surface.Triangles.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  }
  return surface;
}

Surface MakeMask(int subdivisions, double jawAngle)
{
  const Surface sphere = MakeSphere(subdivisions);
  // Which triangles stay: the front, without the eyes and the mouth.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index t = 0; t < sphere.Triangles.rows(); ++t)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double lowest = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      c += sphere.Points.row(sphere.Triangles(t, k)).transpose() / 3.0;
      lowest = std::min(lowest, sphere.Points(sphere.Triangles(t, k), 2));
    }
    const bool eye = c.z() > 0.0 &&
      (std::hypot(c.x() - 0.35, c.y() - 0.3) < 0.14 ||
        std::hypot(c.x() + 0.35, c.y() - 0.3) < 0.14);
    const bool mouth = c.z() > 0.0 && std::abs(c.y() + 0.35) < 0.05 && std::abs(c.x()) < 0.35;
    if (lowest > -0.2 && !eye && !mouth)
    {
      kept.push_back(t);
    }
  }
  // The points the kept triangles use, in the sphere's order.
  std::vector<int> index(sphere.Points.rows(), -1);
  for (Eigen::Index t : kept)
  {
    for (int k = 0; k < 3; ++k)
    {
      index[sphere.Triangles(t, k)] = 0;
    }
  }
  int used = 0;
  for (int& i : index)
  {
    i = i == 0 ? used++ : -1;
  }
  Surface mask;
  mask.Points.resize(used, 3);
  for (Eigen::Index p = 0; p < sphere.Points.rows(); ++p)
  {
    if (index[p] < 0)
    {
      continue;
    }
    Eigen::Vector3d x = sphere.Points.row(p).transpose();
    // The jaw: below the mouth, fading in over 0.15 below the slit's lower lip.
    const double below = std::clamp((-0.4 - x.y()) / 0.15 + 1.0, 0.0, 1.0);
    const double fade = below * below * (3.0 - 2.0 * below);
    if (fade > 0.0 && jawAngle != 0.0)
    {
      const Eigen::Vector3d hinge(0.0, -0.1, -0.6);
      x = hinge + Eigen::AngleAxisd(fade * jawAngle, Eigen::Vector3d::UnitX()) * (x - hinge);
    }
    mask.Points.row(index[p]) = x.transpose();
  }
  mask.Triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t t = 0; t < kept.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      mask.Triangles(static_cast<Eigen::Index>(t), k) = index[sphere.Triangles(kept[t], k)];
    }
  }
  return mask;
}

Surface MakeBar(int around, int along, double length, double radius, double bendAngle)
{
  std::vector<Eigen::Vector3d> straight;
  for (int j = 0; j <= along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double phi = 2.0 * M_PI * i / around;
      straight.emplace_back(radius * std::cos(phi), radius * std::sin(phi), length * j / along);
    }
  }
  const int bottom = static_cast<int>(straight.size());
  straight.emplace_back(0.0, 0.0, 0.0);
  const int top = static_cast<int>(straight.size());
  straight.emplace_back(0.0, 0.0, length);
  std::vector<Eigen::Vector3i> f;
  auto ring = [&](int j, int i) { return j * around + (i % around); };
  for (int j = 0; j < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      f.push_back({ ring(j, i), ring(j, i + 1), ring(j + 1, i + 1) });
      f.push_back({ ring(j, i), ring(j + 1, i + 1), ring(j + 1, i) });
    }
  }
  for (int i = 0; i < around; ++i)
  {
    f.push_back({ bottom, ring(0, i + 1), ring(0, i) });
  }
  for (int i = 0; i < around; ++i) // the top cap last: dropping it opens the bar
  {
    f.push_back({ top, ring(along, i), ring(along, i + 1) });
  }
  Surface surface;
  surface.Points.resize(static_cast<Eigen::Index>(straight.size()), 3);
  for (size_t k = 0; k < straight.size(); ++k)
  {
    Eigen::Vector3d p = straight[k];
    if (std::abs(bendAngle) > 0.0)
    {
      const double bendRadius = length / bendAngle;
      const double angle = p.z() / length * bendAngle;
      const double r = bendRadius - p.x();
      p = Eigen::Vector3d(bendRadius - r * std::cos(angle), p.y(), r * std::sin(angle));
    }
    surface.Points.row(static_cast<Eigen::Index>(k)) = p.transpose();
  }
  surface.Triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t k = 0; k < f.size(); ++k)
  {
    surface.Triangles.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  }
  return surface;
}

Surface ReadAsciiPly(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  std::string line;
  long vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header")
  {
    std::istringstream words(line);
    std::string a, b;
    long n = 0;
    words >> a >> b >> n;
    if (a == "element" && b == "vertex")
    {
      vertices = n;
    }
    if (a == "element" && b == "face")
    {
      faces = n;
    }
  }
  Surface surface;
  surface.Points.resize(vertices, 3);
  for (long i = 0; i < vertices; ++i)
  {
    in >> surface.Points(i, 0) >> surface.Points(i, 1) >> surface.Points(i, 2);
    std::getline(in, line);
  }
  surface.Triangles.resize(faces, 3);
  for (long f = 0; f < faces; ++f)
  {
    int n;
    in >> n >> surface.Triangles(f, 0) >> surface.Triangles(f, 1) >> surface.Triangles(f, 2);
    if (n != 3)
    {
      throw std::runtime_error(path + ": only triangles are read here");
    }
  }
  return surface;
}

springblend::Points RigidlyMoved(const springblend::Points& points, double angle,
  const Eigen::Vector3d& axis, const Eigen::Vector3d& translation)
{
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  springblend::Points moved(points.rows(), 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    moved.row(i) = (R * points.row(i).transpose() + translation).transpose();
  }
  return moved;
}

Ball MakeBall(int subdivisions, const springblend::StiffnessOptions& stiffness)
{
  const Surface sphere = MakeSphere(subdivisions);
  const springblend::TetMesh mesh = springblend::Tetrahedralize(sphere.Points, sphere.Triangles);
  Ball ball;
  ball.Network = springblend::BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
    static_cast<int>(sphere.Points.rows()), mesh.Tets, sphere.Triangles, stiffness);
  ball.Rest = mesh.Coordinates;
  return ball;
}

springblend::Points Perturbed(const springblend::Points& points, double amount, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amount, amount);
  springblend::Points x = points;
  for (Eigen::Index i = 0; i < x.size(); ++i)
  {
    x.data()[i] += noise(random);
  }
  return x;
}

} // namespace springblend_test
