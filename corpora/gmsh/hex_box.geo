// Unit cube of 2 x 2 x 2 hexahedra (transfinite, recombined): tetmesh cannot use hexahedra
// and must say so (bad/), not skip them.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Transfinite Curve{:} = 3;
Transfinite Surface{:};
Recombine Surface{:};
Transfinite Volume{1};
Recombine Volume{1};
