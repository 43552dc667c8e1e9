// Name tag: a 78 x 24 x 3 mm plate with rounded corners, a key-ring hole,
// a raised rim and the word "mlslice" raised 1.5 mm in Liberation Sans
// (size 10). Letters give many small islands, sharp serifless corners
// and the separate dots of the i's.
// Units: mm.

L = 78; W = 24; T = 3;
r = 4;
$fn = 40;

module outline(inset = 0) hull() {
    for (x = [r, L - r], y = [r, W - r])
        translate([x, y]) circle(r = r - inset);
}

difference() {
    union() {
        linear_extrude(height = T) outline();
        // raised rim, 1.2 mm wide and 1 mm high, sunk 0.5 mm into the plate
        translate([0, 0, T - 0.5]) linear_extrude(height = 1.5)
            difference() { outline(1); outline(2.2); }
        // raised lettering, sunk 0.5 mm into the plate
        translate([15, W / 2, T - 0.5]) linear_extrude(height = 2)
            text("mlslice", size = 10, font = "Liberation Sans",
                 halign = "left", valign = "center");
    }
    // key-ring hole near the left end
    translate([7.5, W / 2, -1]) cylinder(d = 5, h = T + 2);
}
