// Machined block, 60 x 40 x 25 mm, with chamfers and fillets at several
// angles and a countersunk screw hole:
//   top-left edge:    45 deg chamfer, 5 mm
//   top-right edge:   30 deg chamfer (face 30 deg from the top), 8 mm wide
//   top-back edge:    60 deg chamfer (face 60 deg from the top), 3 mm wide
//   top-front edge:   4 mm round fillet
//   two left vertical edges: 6 mm round fillets
//   right-front vertical edge: 60 deg chamfer
//   countersunk M5 hole: 5.5 mm through, 90 deg countersink 11 mm across.
// The block is the intersection of three prisms, each the extrusion of one
// 2D view (plan, side, front), so every chamfer and fillet is exact in its
// own view. Each prism overshoots the others except on the faces it alone
// defines, so no two operands share a face.
// Units: mm.

L = 60; W = 40; H = 25;
$fn = 48;

// plan view (x-y): rounded left corners, chamfered right-front corner
module plan() hull() {
    translate([6, 6]) circle(r = 6);
    translate([6, W - 6]) circle(r = 6);
    polygon([[L - 5, 0], [L, 5 * tan(60)], [L, W], [L - 1, W]]);
}

// side view (x-z): 45 deg chamfer at the left, 30 deg at the right; the top
// of this view is above the block (the real top comes from the front view)
function side() = [[-1, -1], [L + 1, -1],
                   [L + 1, H - (L + 1 - (L - 8)) * tan(30)],
                   [(L - 8) - 5 / tan(30), H + 5],
                   [10, H + 5], [-1, H - 6]];

// front view (y-z): fillet at the front, 60 deg chamfer at the back
function front() = concat(
    [[-1, 0], [W + 1, 0], [W + 1, H - (W + 1 - (W - 3)) * tan(60)], [W - 3, H]],
    [for (a = [90 : 5 : 180]) [4 + 4 * cos(a), H - 4 + 4 * sin(a)]],
    [[-1, H - 4]]);

difference() {
    intersection() {
        translate([0, 0, -1]) linear_extrude(height = H + 2) plan();
        // side view extruded along y
        translate([0, W + 1, 0]) rotate([90, 0, 0])
            linear_extrude(height = W + 2) polygon(side());
        // front view extruded along x
        translate([-1, 0, 0]) rotate([90, 0, 90])
            linear_extrude(height = L + 2) polygon(front());
    }
    // countersunk hole at the middle of the top
    translate([L / 2, W / 2, 0]) {
        translate([0, 0, -1]) cylinder(d = 5.5, h = H - 1.5, $fn = 36);
        // 90 deg cone: radius 2.25 at z = H - 3.25, 6.25 at z = H + 0.75
        translate([0, 0, H - 3.25]) cylinder(r1 = 2.25, r2 = 6.25, h = 4, $fn = 40);
    }
}
