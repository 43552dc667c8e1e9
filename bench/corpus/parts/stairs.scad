// Staircase block: a flight of 10 steps (18 mm run, 7.5 mm rise, 40 mm wide)
// on a 4 mm floor slab, with a 30 mm landing at the top and an 8 mm cable duct
// across under the landing. Every tread is a horizontal face at its own height,
// so a slicer meets a flat face every 7.5 mm.
// Units: mm. The side profile is one polygon extruded across the width, so
// the steps themselves need no boolean operations.

steps = 10;
run   = 18;     // tread depth (x)
rise  = 7.5;    // riser height (z)
width = 40;     // stair width (y)
base  = 4;      // floor slab under the first step
land  = 30;     // landing depth at the top
length = steps * run + land;

// Side profile in the x-z plane, counter-clockwise: along the floor, up the
// back of the landing, then down the treads and risers to the front.
function profile() = concat(
    [[0, 0], [length, 0], [length, base + steps * rise]],
    [for (i = [steps - 1 : -1 : 0]) each [
        [(i + 1) * run, base + (i + 1) * rise],   // front edge of tread i+1
        [(i + 1) * run, base + i * rise]          // foot of riser i+1
    ]],
    [[0, base + 0 * rise]]
);

difference() {
    // extrude along +y: rotate the x-y extrusion so its y becomes z
    rotate([90, 0, 0]) translate([0, 0, -width])
        linear_extrude(height = width) polygon(profile());
    // an 8 mm cable duct along y under the landing, clear of all faces
    translate([length - land / 2, -1, base + steps * rise / 2])
        rotate([-90, 0, 0]) cylinder(d = 8, h = width + 2, $fn = 32);
}
