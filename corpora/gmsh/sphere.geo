// Unit sphere surface (physical surface 5), for tetmesh -p.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Physical Surface(5) = {1};
Mesh.MeshSizeMin = 0.45;
Mesh.MeshSizeMax = 0.45;
