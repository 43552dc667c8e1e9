// Tunnelled cube: a 40 mm block bored through in x, y and z by a 3 x 3 grid
// of round tunnels per direction on a 12 mm pitch, like a lightweighted
// manifold block or a lattice test coupon. Tunnels of different directions
// cross inside, so the solid is one piece of high genus.
//
// The three directions use slightly different bores (10.5, 10.2, 9.9 mm)
// so no two crossing tunnels have equal radii (equal-radius crossings meet
// at singular points) and no faces coincide. Thinnest walls: 1.5 mm
// between parallel x tunnels, 1.8 mm (y), 2.1 mm (z), 1.65-1.95 mm between
// skew tunnels; at least 2.75 mm of outer shell beside every tunnel.
// Units: mm.

side  = 40;
pitch = 12;
bore  = [10.5, 10.2, 9.9];   // tunnel diameters along x, y, z
$fn   = 32;

module tunnel(d) {
    // a bore along z through the whole block, 1 mm past each face
    translate([0, 0, -side / 2 - 1]) cylinder(d = d, h = side + 2);
}

difference() {
    cube(side, center = true);
    for (i = [-1 : 1], j = [-1 : 1]) {
        translate([0, i * pitch, j * pitch]) rotate([0, 90, 0]) tunnel(bore[0]);
        translate([i * pitch, 0, j * pitch]) rotate([90, 0, 0]) tunnel(bore[1]);
        translate([i * pitch, j * pitch, 0]) tunnel(bore[2]);
    }
}
