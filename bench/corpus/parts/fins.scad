// Heat sink: a 56 x 40 x 4 mm base plate carrying ten parallel 1.2 mm fins,
// 20 mm tall, on a 4.5 mm pitch (3.3 mm air gaps), plus a tapered blade fin
// at one end whose section narrows from 3 mm at the root to a 0.3 mm edge
// at the top. Thin walls and one knife edge: hard for any slicer that
// samples the surface coarsely.
// Units: mm.

base   = [56, 40, 4];
fins   = 10;
fin_t  = 1.2;    // fin thickness (x)
fin_h  = 20;     // fin height above the plate
pitch  = 4.5;
first  = 4;      // x of the first fin's left face
blade_x = 51;    // x of the blade's mid-plane
blade_root = 3;  // blade thickness at the plate
blade_tip  = 0.3;// blade thickness at its top edge
blade_h = 22;    // blade height above the plate

union() {
    cube(base);
    // straight fins, sunk 0.5 mm into the plate so the union overlaps
    for (i = [0 : fins - 1])
        translate([first + i * pitch, 0, base[2] - 0.5])
            cube([fin_t, base[1], fin_h + 0.5]);
    // tapered blade: a thin trapezoid in the x-z plane, extruded along y
    translate([blade_x, base[1], base[2] - 0.5]) rotate([90, 0, 0])
        linear_extrude(height = base[1])
            polygon([[-blade_root / 2, 0], [blade_root / 2, 0],
                     [blade_tip / 2, blade_h + 0.5], [-blade_tip / 2, blade_h + 0.5]]);
}
