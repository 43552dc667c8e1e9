// Perforated mounting plate, 100 x 60 x 6 mm, with a 6 x 4 grid of 5 mm
// clearance holes on a 15 mm pitch plus four 4 mm corner holes: 28 through
// holes, so the solid has genus 28.
// Units: mm.

size = [100, 60, 6];
pitch = 15;
$fn = 32;

difference() {
    cube(size);
    // 6 x 4 grid centred on the plate
    for (i = [0 : 5], j = [0 : 3])
        translate([size[0] / 2 + (i - 2.5) * pitch,
                   size[1] / 2 + (j - 1.5) * pitch, -1])
            cylinder(d = 5, h = size[2] + 2);
    // corner mounting holes, 4 mm in from each edge
    for (x = [4, size[0] - 4], y = [4, size[1] - 4])
        translate([x, y, -1]) cylinder(d = 4, h = size[2] + 2);
}
