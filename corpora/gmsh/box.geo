// Unit cube, one physical surface per face (markers 11-16), one physical volume (3).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
For i In {1:6}
  Physical Surface(10 + i) = {i};
EndFor
Physical Volume(3) = {1};
Mesh.MeshSizeMin = 0.6;
Mesh.MeshSizeMax = 0.6;
