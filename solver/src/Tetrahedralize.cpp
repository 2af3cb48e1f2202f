#include "springblend/Tetrahedralize.h"

#include "springblend/Geometry.h"

#define TETLIBRARY
#include <tetgen.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace springblend
{

TetMesh Tetrahedralize(
  const Points& surface, const Triangles& triangles, const TetrahedralizeOptions& options)
{
  if (options.RadiusEdgeRatio < 1.0)
  {
    throw Error("the TetGen radius-edge ratio must be at least 1.0, got " +
      std::to_string(options.RadiusEdgeRatio));
  }
  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.rows());
  in.pointlist = new REAL[3 * in.numberofpoints];
  std::copy(surface.data(), surface.data() + 3 * in.numberofpoints, in.pointlist);
  in.numberoffacets = static_cast<int>(triangles.rows());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c)
    {
      facet.polygonlist[0].vertexlist[c] = triangles(f, c);
    }
  }

  // TetGen 1.5 reports failure by throwing an int, but only after freeing its mesh, which its
  // destructor then frees again: any failure inside tetrahedralize() crashes the process. So
  // first run the detection mode (-d), which never fails, and refuse a self-intersecting
  // surface before the constrained mode can crash on it.
  {
    tetgenio detected;
    char detect[] = "pdQ";
    try
    {
      tetrahedralize(detect, &in, &detected);
    }
    catch (...)
    {
      throw Error("TetGen could not read the surface");
    }
    if (detected.numberoftrifaces > 0)
    {
      throw SelfIntersectionError(detected.numberoftrifaces);
    }
  }

  // p: piecewise linear complex; q: quality bound; Y: no Steiner points on the surface (its
  // points stay first, in input order); Q: quiet.
  std::ostringstream switches;
  switches.precision(6);
  switches << "pq" << options.RadiusEdgeRatio;
  if (options.MaxVolumeFraction > 0.0)
  {
    const double volume = std::abs(SignedVolume(surface, triangles));
    switches << "a" << std::scientific << options.MaxVolumeFraction * volume;
  }
  switches << "YQ";
  std::string text = switches.str();

  tetgenio out;
  try
  {
    tetrahedralize(text.data(), &in, &out);
  }
  catch (int code)
  {
    throw Error("TetGen could not tetrahedralize the surface (error " + std::to_string(code) + ")");
  }
  catch (...)
  {
    throw Error("TetGen could not tetrahedralize the surface");
  }
  if (out.numberofpoints < in.numberofpoints || out.numberoftetrahedra == 0)
  {
    throw Error("TetGen produced no tetrahedra for the surface");
  }

  TetMesh mesh;
  mesh.Coordinates.resize(out.numberofpoints, 3);
  std::copy(out.pointlist, out.pointlist + 3 * out.numberofpoints, mesh.Coordinates.data());
  for (int p = 0; p < in.numberofpoints; ++p)
  {
    if ((mesh.Coordinates.row(p) - surface.row(p)).norm() > 0.0)
    {
      throw Error("TetGen moved or reordered surface point " + std::to_string(p));
    }
  }
  mesh.Tets.resize(out.numberoftetrahedra, 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      mesh.Tets(t, c) = out.tetrahedronlist[t * out.numberofcorners + c];
    }
  }
  const Eigen::VectorXd volumes = TetrahedronVolumes(mesh.Coordinates, mesh.Tets);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    if (volumes[t] < 0.0)
    {
      std::swap(mesh.Tets(t, 2), mesh.Tets(t, 3));
    }
  }
  return mesh;
}

} // namespace springblend
