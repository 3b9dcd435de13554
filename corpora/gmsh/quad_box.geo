// Unit cube surface meshed with 3 x 3 quadrangles per face (planar, so -p takes them as
// 4-corner facets); no physical groups, so the markers are the surface entity tags.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Transfinite Curve{:} = 4;
Transfinite Surface{:};
Recombine Surface{:};
