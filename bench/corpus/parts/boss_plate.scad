// Mounting plate with six cylindrical bosses of different heights, like the
// standoffs of an electronics enclosure floor. Each boss has a blind pilot
// hole for a self-tapping screw, so the part has flat faces (plate top,
// boss tops, hole bottoms) at many different heights.
// Units: mm.

plate = [90, 60, 3];
$fn = 40;

// [x, y, boss diameter, boss height above the plate, pilot hole diameter]
bosses = [
    [12, 12, 10,  4, 2.5],
    [45, 12,  8,  7, 2.0],
    [78, 12, 12, 10, 3.0],
    [12, 48,  9, 13, 2.5],
    [45, 48, 14, 16, 3.5],
    [78, 48,  7, 20, 2.0]
];

difference() {
    union() {
        cube(plate);
        for (b = bosses)
            // start 0.5 mm inside the plate so the union overlaps
            translate([b[0], b[1], plate[2] - 0.5])
                cylinder(d = b[2], h = b[3] + 0.5);
        // a stiffening rib between the two middle bosses
        translate([45 - 1.5, 12, plate[2] - 0.5]) cube([3, 36, 5.5]);
    }
    for (b = bosses)
        // blind pilot hole: stops 1 mm above the plate bottom
        translate([b[0], b[1], 1]) cylinder(d = b[4], h = plate[2] + b[3]);
}
