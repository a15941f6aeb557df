// The solid between the spheres of radius 0.5 and 1 about the origin (S^2 x I: chi = 2, its
// boundary two spheres), meshed coarsely by gmsh: make-fixtures.sh.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1.0};
Sphere(2) = {0, 0, 0, 0.5};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Mesh.CharacteristicLengthMin = 0.45;
Mesh.CharacteristicLengthMax = 0.45;
