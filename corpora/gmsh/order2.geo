// A coarse unit cube of 10-node tetrahedra (gmsh -order 2), physical volume 4.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Surface(1) = {1, 2, 3, 4, 5, 6};
Physical Volume(4) = {1};
Mesh.MeshSizeMin = 1;
Mesh.MeshSizeMax = 1;
