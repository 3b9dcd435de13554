// Two unit cubes sharing the face x = 1, glued into one conforming mesh: physical volumes 1
// and 2, every surface (the shared one too) in physical surface 9.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume(1) = {1};
Physical Volume(2) = {2};
Physical Surface(9) = Surface{:};
Mesh.MeshSizeMin = 0.7;
Mesh.MeshSizeMax = 0.7;
