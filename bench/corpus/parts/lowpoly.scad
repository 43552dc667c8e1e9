// Low-poly control knob: an octagonal grip ($fn = 8), a 12-segment ball
// cap ($fn = 12) and a 16-sided shaft collar ($fn = 16), overlapping. The
// flat facets of the coarse polygons meet at sharp creases at many angles.
// Units: mm.

union() {
    // 16-sided collar that sits on the panel, with a D-shaft bore
    difference() {
        cylinder(d = 18, h = 8, $fn = 16);
        translate([0, 0, -1]) difference() {
            cylinder(d = 6, h = 7, $fn = 16);
            translate([1.5, -4, -1]) cube([4, 8, 9]);   // the D flat
        }
    }
    // octagonal grip, overlapping the collar by 1 mm
    translate([0, 0, 7]) cylinder(d1 = 26, d2 = 22, h = 14, $fn = 8);
    // 12-segment ball cap, its centre inside the grip
    translate([0, 0, 19]) sphere(d = 20, $fn = 12);
}
