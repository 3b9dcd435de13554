#include "cli/help_text.h"

namespace tetmesh::cli {

std::string usage_text() {
  return "Usage: tetmesh [-pq__a__AriYMS__T__dzjo_fengGOkJBNEFICQVvh] input_file\n"
         "  input_file: .node (Delaunay tetrahedralization), .poly .smesh .off .ply .stl .mesh\n"
         "  .msh (with -p), or a mesh base name (with -r).\n"
         "Run 'tetmesh -h' for the list of switches.\n";
}

std::string version_text() {
  return std::string("tetmesh ") + TETMESH_VERSION +
         " - a TetGen 1.4 compatible tetrahedral mesh generator\n";
}

std::string help_text() {
  return usage_text() +
         "\nSwitches (numbers are glued to their switch, e.g. -pq1.414a0.1):\n"
         "  -p   Tetrahedralizes a piecewise linear complex (.poly .smesh .off .ply .stl .mesh\n"
         "       or .msh).\n"
         "  -q   Quality mesh generation; a minimum radius-edge ratio may follow (default 2.0).\n"
         "  -a   Applies a maximum tetrahedron volume constraint (a number, or region/.vol bounds).\n"
         "  -A   Assigns region attributes to tetrahedra (-AA: every region gets one).\n"
         "  -r   Reconstructs and refines a previously generated mesh.\n"
         "  -i   Inserts the additional points of xxx-a.node into the mesh.\n"
         "  -Y   Suppresses splitting of boundary facets/segments (-YY: also interior ones).\n"
         "  -M   Does not merge coplanar facets.\n"
         "  -S   Sets a maximum number of added Steiner points (e.g. -S1000).\n"
         "  -T   Sets the tolerance for coplanar tests (default 1e-8).\n"
         "  -d   Detects intersections of PLC facets (with -p): lists the intersecting pairs,\n"
         "       writes their triangles to .face (and the points to .node) and exits with 4.\n"
         "  -z   Numbers all output items starting from zero.\n"
         "  -j   Jettisons unused vertices from the output .node file (the default).\n"
         "  -o2  Generates second-order (10-node) tetrahedra.\n"
         "  -f   Outputs all faces (not only boundary faces) to the .face file.\n"
         "  -e   Outputs edges (subsegments) to the .edge file.\n"
         "  -n   Outputs tetrahedra neighbours to the .neigh file.\n"
         "  -g   Outputs the mesh to a .mesh file for Medit.\n"
         "  -G   Outputs the mesh to .msh and .face.msh files for Gid (-GG: a gmsh 4.1 .msh\n"
         "       file instead, with region attributes and facet markers as physical groups).\n"
         "  -O   Outputs the boundary to an .off file for Geomview.\n"
         "  -k   Outputs the mesh to a legacy ASCII .vtk file for ParaView (-kk: an XML .vtu\n"
         "       file with binary data), with markers, region attributes and tet quality.\n"
         "  -J   No jettison of unused vertices from the output .node file.\n"
         "  -B   Suppresses boundary markers in the output files.\n"
         "  -N   Suppresses the output .node file.\n"
         "  -E   Suppresses the output .ele file.\n"
         "  -F   Suppresses the output .face file.\n"
         "  -I   Suppresses mesh iteration numbers (and the .node file).\n"
         "  -C   Checks the consistency of the final mesh (-CC: also Delaunay and quality).\n"
         "  -Q   Quiet: no terminal output except errors.\n"
         "  -V   Verbose: detailed information (-VV, -VVV: more).\n"
         "  -v   Prints the version information.\n"
         "  -h   Help: this text.\n";
}

}  // namespace tetmesh::cli
