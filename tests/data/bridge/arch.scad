// An arch: two 10 mm pillars 10 mm apart under a 3 mm slab (30 x 20 x 8 mm), the gap's
// ceiling at z = 5 mm: a bridge of 10 mm over air.
difference() {
    cube([30, 20, 8]);
    translate([10, -1, -1]) cube([10, 22, 6]);
}
