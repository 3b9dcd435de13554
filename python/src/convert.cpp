#include "convert.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <climits>
#include <string>
#include <utility>
#include <vector>

namespace tetmesh::python {
namespace {

bool has(const py::dict& d, const char* key) { return d.contains(key) && !d[key].is_none(); }

// The object as a 1-D (cols == 0) or 2-D array (cols > 0 columns, < 0 any) whose dtype is
// one of `kinds` (numpy kind letters); an empty object is an empty array of any shape.
py::array as_array(const py::handle& obj, const char* name, int cols, const char* kinds) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(std::string(name) + ": expected an array-like of numbers");
  if (a.size() == 0) return a;
  const char kind = a.dtype().kind();
  if (std::string(kinds).find(kind) == std::string::npos)
    throw py::type_error(std::string(name) + ": expected " +
                         (std::string(kinds) == "iu" ? "integers" : "real numbers") +
                         ", got dtype " + std::string(py::str(a.dtype())));
  const int want_ndim = cols == 0 ? 1 : 2;
  if (a.ndim() != want_ndim || (cols > 0 && a.shape(1) != cols)) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? "," : "") + std::to_string(a.shape(i));
    shape += a.ndim() == 1 ? ",)" : ")";
    std::string want = cols == 0 ? "(n,)" : cols > 0 ? "(n," + std::to_string(cols) + ")" : "(n,k)";
    throw py::value_error(std::string(name) + ": expected shape " + want + ", got " + shape);
  }
  return a;
}

std::vector<double> doubles(const py::handle& obj, const char* name, int cols,
                            int* cols_out = nullptr) {
  py::array a = as_array(obj, name, cols, "fiu");
  if (a.size() == 0) {
    if (cols_out) *cols_out = 0;
    return {};
  }
  auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (cols_out) *cols_out = a.ndim() == 2 ? static_cast<int>(a.shape(1)) : 1;
  return std::vector<double>(d.data(), d.data() + d.size());
}

std::vector<int> ints(const py::handle& obj, const char* name, int cols, int* cols_out = nullptr) {
  py::array a = as_array(obj, name, cols, "iu");
  if (a.size() == 0) {
    if (cols_out) *cols_out = 0;
    return {};
  }
  auto l = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  if (cols_out) *cols_out = a.ndim() == 2 ? static_cast<int>(a.shape(1)) : 1;
  std::vector<int> out(static_cast<std::size_t>(l.size()));
  for (py::ssize_t i = 0; i < l.size(); ++i) {
    const long long v = l.data()[i];
    if (v < INT_MIN || v > INT_MAX)
      throw py::value_error(std::string(name) + ": value " + std::to_string(v) +
                            " does not fit a 32-bit index");
    out[static_cast<std::size_t>(i)] = static_cast<int>(v);
  }
  return out;
}

// facets: a list whose items are polygons (lists of ints) or lists of polygons.
std::vector<Facet> facet_list(const py::handle& obj) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    throw py::type_error("facets: expected an (m,3) integer array or a list of polygons");
  std::vector<Facet> facets;
  py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  facets.reserve(seq.size());
  for (std::size_t f = 0; f < seq.size(); ++f) {
    const std::string name = "facets[" + std::to_string(f) + "]";
    py::object item = seq[f];
    py::array probe = py::array::ensure(item);
    Facet facet;
    if (probe && probe.ndim() == 1 && probe.size() > 0) {
      facet.polygons.push_back(ints(probe, name.c_str(), 0));
    } else if (py::isinstance<py::sequence>(item) && !py::isinstance<py::str>(item)) {
      for (const py::handle polygon : py::reinterpret_borrow<py::sequence>(item))
        facet.polygons.push_back(ints(polygon, name.c_str(), 0));
    } else {
      throw py::type_error(name +
                           ": expected a polygon (list of point indices) or a list of polygons");
    }
    for (const auto& p : facet.polygons)
      if (p.empty()) throw py::value_error(name + ": a polygon has no corners");
    if (facet.polygons.empty()) throw py::value_error(name + ": a facet has no polygons");
    facets.push_back(std::move(facet));
  }
  return facets;
}

// A numpy array that owns the vector's buffer: cols < 0 gives shape (n,), else (rows, cols).
template <typename T>
py::array_t<T> moved(std::vector<T>&& v, py::ssize_t cols, py::ssize_t rows = -1) {
  auto* owner = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  const auto n = static_cast<py::ssize_t>(owner->size());
  const auto item = static_cast<py::ssize_t>(sizeof(T));
  if (cols < 0) return py::array_t<T>({n}, {item}, owner->data(), free_when_done);
  if (rows < 0 || rows * cols != n) rows = cols > 0 ? n / cols : 0;  // never past the buffer
  return py::array_t<T>({rows, cols}, {cols * item, item}, owner->data(), free_when_done);
}

}  // namespace

MeshData mesh_from_dict(const py::dict& d) {
  MeshData m;
  if (has(d, "first_number")) m.first_number = d["first_number"].cast<int>();
  if (has(d, "points")) m.points = doubles(d["points"], "points", 3);
  const std::size_t n = m.num_points();
  if (has(d, "point_attributes")) {
    py::array a = as_array(d["point_attributes"], "point_attributes", -1, "fiu");
    m.point_attributes = doubles(a, "point_attributes", -1, &m.num_point_attributes);
    if (!m.point_attributes.empty() && static_cast<std::size_t>(a.shape(0)) != n)
      throw py::value_error("point_attributes: expected one row per point (" + std::to_string(n) +
                            "), got " + std::to_string(a.shape(0)));
  }
  if (has(d, "point_markers")) {
    m.point_markers = ints(d["point_markers"], "point_markers", 0);
    if (!m.point_markers.empty() && m.point_markers.size() != n)
      throw py::value_error("point_markers: expected one per point (" + std::to_string(n) +
                            "), got " + std::to_string(m.point_markers.size()));
  }
  if (has(d, "tets")) {
    m.tets = ints(d["tets"], "tets", -1, &m.corners_per_tet);
    if (m.tets.empty()) m.corners_per_tet = 4;
    if (m.corners_per_tet != 4 && m.corners_per_tet != 10)
      throw py::value_error("tets: expected 4 or 10 corners per tet, got " +
                            std::to_string(m.corners_per_tet));
  }
  if (has(d, "tet_attributes")) {
    m.tet_attributes = doubles(d["tet_attributes"], "tet_attributes", -1, &m.num_tet_attributes);
    if (m.num_tet_attributes > 0 && m.tet_attributes.size() != m.num_tets() * m.num_tet_attributes)
      throw py::value_error("tet_attributes: expected one row per tet");
  }
  if (has(d, "tet_volumes")) m.tet_volumes = doubles(d["tet_volumes"], "tet_volumes", 0);
  if (has(d, "neighbors")) m.neighbors = ints(d["neighbors"], "neighbors", 4);
  if (has(d, "faces")) m.trifaces = ints(d["faces"], "faces", 3);
  if (has(d, "face_markers")) m.triface_markers = ints(d["face_markers"], "face_markers", 0);
  if (has(d, "edges")) m.edges = ints(d["edges"], "edges", 2);
  if (has(d, "edge_markers")) m.edge_markers = ints(d["edge_markers"], "edge_markers", 0);
  if (has(d, "holes")) m.holes = doubles(d["holes"], "holes", 3);
  if (has(d, "regions")) {
    int cols = 0;
    std::vector<double> r = doubles(d["regions"], "regions", -1, &cols);
    if (!r.empty() && cols != 4 && cols != 5)
      throw py::value_error("regions: expected shape (r,5) x,y,z,attribute,max_volume or (r,4)");
    for (std::size_t i = 0; cols > 0 && i < r.size() / cols; ++i) {
      for (int k = 0; k < 4; ++k) m.regions.push_back(r[i * cols + k]);
      m.regions.push_back(cols == 5 ? r[i * cols + 4] : -1.0);  // (r,4): no volume bound
    }
  }
  if (has(d, "triangles")) {
    int cols = 0;
    std::vector<int> t = ints(d["triangles"], "facets", -1, &cols);
    for (std::size_t i = 0; cols > 0 && i < t.size() / cols; ++i)
      m.facets.push_back(
          Facet{{std::vector<int>(t.begin() + i * cols, t.begin() + (i + 1) * cols)}, {}});
  }
  if (has(d, "facets")) {
    std::vector<Facet> more = facet_list(d["facets"]);
    m.facets.insert(m.facets.end(), more.begin(), more.end());
  }
  if (has(d, "facet_markers")) {
    m.facet_markers = ints(d["facet_markers"], "markers", 0);
    if (!m.facet_markers.empty() && m.facet_markers.size() != m.facets.size())
      throw py::value_error("markers: expected one per facet (" + std::to_string(m.facets.size()) +
                            "), got " + std::to_string(m.facet_markers.size()));
  }
  if (has(d, "facet_holes")) {
    py::object obj = d["facet_holes"];
    if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
      throw py::type_error("facet_holes: expected a list with one entry per facet");
    py::sequence holes = py::reinterpret_borrow<py::sequence>(obj);
    if (holes.size() != m.facets.size())
      throw py::value_error("facet_holes: expected one entry (None or an (h,3) array) per facet (" +
                            std::to_string(m.facets.size()) + "), got " +
                            std::to_string(holes.size()));
    for (std::size_t f = 0; f < holes.size(); ++f) {
      if (holes[f].is_none()) continue;
      const std::string name = "facet_holes[" + std::to_string(f) + "]";
      m.facets[f].holes = doubles(holes[f], name.c_str(), 3);
    }
  }
  if (has(d, "facet_sources")) {
    py::object obj = d["facet_sources"];
    if (!py::isinstance<py::dict>(obj))
      throw py::type_error("facet_sources: expected None or a dict with file, places, bytes");
    py::dict sources = py::reinterpret_borrow<py::dict>(obj);
    if (has(sources, "file")) m.facet_sources.file = py::str(sources["file"]);
    if (has(sources, "places")) {
      py::array a = as_array(sources["places"], "facet_sources places", 0, "iu");
      auto l = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
      if (a.size() > 0) m.facet_sources.places.assign(l.data(), l.data() + l.size());
    }
    if (has(sources, "bytes")) m.facet_sources.bytes = sources["bytes"].cast<bool>();
  }
  return m;
}

py::dict mesh_to_dict(MeshData&& m) {
  py::dict d;
  d["first_number"] = m.first_number;
  const auto points = static_cast<py::ssize_t>(m.num_points());
  const auto tets = static_cast<py::ssize_t>(m.num_tets());
  d["points"] = moved(std::move(m.points), 3);
  d["point_attributes"] = moved(std::move(m.point_attributes), m.num_point_attributes, points);
  d["point_markers"] = moved(std::move(m.point_markers), -1);
  d["tets"] = moved(std::move(m.tets), m.corners_per_tet);
  d["tet_attributes"] = moved(std::move(m.tet_attributes), m.num_tet_attributes, tets);
  d["tet_volumes"] = moved(std::move(m.tet_volumes), -1);
  d["neighbors"] = moved(std::move(m.neighbors), 4);
  d["faces"] = moved(std::move(m.trifaces), 3);
  d["face_markers"] = moved(std::move(m.triface_markers), -1);
  d["edges"] = moved(std::move(m.edges), 2);
  d["edge_markers"] = moved(std::move(m.edge_markers), -1);
  d["holes"] = moved(std::move(m.holes), 3);
  d["regions"] = moved(std::move(m.regions), 5);
  py::list facets, facet_holes;
  bool any_facet_holes = false;
  for (auto& f : m.facets) {
    py::list polygons;
    for (auto& p : f.polygons) polygons.append(py::cast(p));
    facets.append(polygons);
    any_facet_holes = any_facet_holes || !f.holes.empty();
    facet_holes.append(moved(std::move(f.holes), 3));
  }
  d["facets"] = facets;
  d["facet_markers"] = moved(std::move(m.facet_markers), -1);
  d["facet_holes"] = any_facet_holes ? py::object(facet_holes) : py::object(py::none());
  if (m.facet_sources.file.empty()) {
    d["facet_sources"] = py::none();
  } else {
    py::dict sources;
    sources["file"] = m.facet_sources.file;
    sources["places"] = moved(std::move(m.facet_sources.places), -1);
    sources["bytes"] = m.facet_sources.bytes;
    d["facet_sources"] = sources;
  }
  return d;
}

}  // namespace tetmesh::python
