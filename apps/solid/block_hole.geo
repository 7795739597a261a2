// A 2 x 1 x 0.5 block with a cylindrical hole (radius 0.2) through its thickness: the base face
// meshed with quadrangles and extruded in layers, so Gmsh gives hexahedra (H8) directly.
lc = 0.125;
// The layers through the thickness follow the in-plane size: geometry.size (Mesh.MeshSizeMax,
// set before this file is read) below lc refines all three directions; at lc, 4 layers.
h = lc;
If (Mesh.MeshSizeMax < lc)
  h = Mesh.MeshSizeMax;
EndIf
Point(1) = {0, 0, 0, lc};
Point(2) = {2, 0, 0, lc};
Point(3) = {2, 1, 0, lc};
Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Point(5) = {1, 0.5, 0, lc};
Point(6) = {1.2, 0.5, 0, lc};
Point(7) = {1, 0.7, 0, lc};
Point(8) = {0.8, 0.5, 0, lc};
Point(9) = {1, 0.3, 0, lc};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Recombine Surface {1};
out[] = Extrude {0, 0, 0.5} { Surface{1}; Layers{Round(0.5 / h)}; Recombine; };
// out[0]: top face, out[1]: the volume, out[2 ...]: the sides, in the order of the base curves.
Physical Surface("zmin") = {1};
Physical Surface("zmax") = {out[0]};
Physical Surface("ymin") = {out[2]};
Physical Surface("load") = {out[3]};
Physical Surface("ymax") = {out[4]};
Physical Surface("fixed") = {out[5]};
Physical Surface("hole") = {out[6], out[7], out[8], out[9]};
Physical Volume("block") = {out[1]};
