// Print-farm plate of sixteen separate small parts on a 4 x 4 grid with a
// 25 mm pitch (every part fits a 20 mm square, so neighbours are at least
// 5 mm apart): cubes, spheres, cylinders, a cone, a washer, a tube, a
// hexagon nut blank, a torus, a pyramid and a stepped pin. All stand on the
// bed, so every low layer cuts all sixteen; several share a top height.
// Units: mm.

pitch = 25;
$fn = 40;

module at(i, j) translate([i * pitch, j * pitch, 0]) children();

// row 0: cubes and spheres
at(0, 0) translate([-5, -5, 0]) cube(10);
at(1, 0) translate([0, 0, 10]) sphere(d = 20);
at(2, 0) translate([-7.5, -7.5, 0]) cube(15);
at(3, 0) translate([0, 0, 5]) sphere(d = 10);

// row 1: cylinders (two share the 10 mm top height of the first cube)
at(0, 1) cylinder(d = 12, h = 10);
at(1, 1) cylinder(d = 20, h = 4);
at(2, 1) cylinder(d = 6, h = 18);
at(3, 1) cylinder(d1 = 18, d2 = 0.01, h = 15);   // cone

// row 2: parts with holes
at(0, 2) difference() {                          // washer
    cylinder(d = 18, h = 2);
    translate([0, 0, -1]) cylinder(d = 8, h = 4);
}
at(1, 2) difference() {                          // tube
    cylinder(d = 14, h = 10);
    translate([0, 0, -1]) cylinder(d = 10, h = 12);
}
at(2, 2) difference() {                          // hex nut blank
    cylinder(d = 16, h = 6, $fn = 6);
    translate([0, 0, -1]) cylinder(d = 8, h = 8);
}
at(3, 2) translate([0, 0, 3])                    // torus lying on the bed
    rotate_extrude($fn = 40) translate([7, 0]) circle(r = 3, $fn = 24);

// row 3: odd shapes
at(0, 3) translate([0, 0, 8]) sphere(d = 16);
at(1, 3) translate([-9, -9, 0]) cube([18, 18, 4]);
at(2, 3) polyhedron(                             // square pyramid
    points = [[-8, -8, 0], [8, -8, 0], [8, 8, 0], [-8, 8, 0], [0, 0, 12]],
    faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [3, 2, 1, 0]]);
at(3, 3) union() {                               // stepped pin
    cylinder(d = 14, h = 4);
    translate([0, 0, 3.5]) cylinder(d = 8, h = 6.5);
    translate([0, 0, 9.5]) cylinder(d = 4, h = 8.5);
}
