// pov-language.pov: objects placed by POV-Ray's language — a recursive macro, #while and
// #for loops, an array, #switch, vrotate and rand(seed()) — flat-lit on black, for a
// silhouette comparison with POV-Ray (the random placements must be POV-Ray's own).
//   povray +Ipov-language.pov +Opov.png +W320 +H240 -D +FN
//   spektral render scenes/pov-language.pov -D width=320 -D height=240
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
background { color rgb 0 }
camera {
  location <0, 4, -11>
  look_at  <0, 0.8, 0>
  right x*image_width/image_height
  angle 55
}
#declare Flat = texture { pigment { color rgb 1 } finish { ambient 1 diffuse 0 } };

// A ring of spheres from a #while loop in a macro with #local names.
#macro Ring(N, Radius, Size)
  #local K = 0;
  #while (K < N)
    sphere { vrotate(<Radius, 0, 0>, <0, K * 360 / N, 0>), Size texture { Flat } }
    #local K = K + 1;
  #end
#end
Ring(7, 3.6, 0.55)

// A recursive macro: a tower of shrinking boxes.
#macro Tower(Level, Base, Y)
  box { <-Base, Y, -Base>, <Base, Y + Base, Base> texture { Flat } }
  #if (Level > 1)
    Tower(Level - 1, Base * 0.7, Y + Base)
  #end
#end
Tower(4, 0.8, 0)

// Random placements: POV-Ray's generator decides where these go.
#declare R = seed(1234);
#for (I, 1, 5)
  #local P = <-4 + 8 * rand(R), 2.5 + 2 * rand(R), 1 + 2 * rand(R)>;
  #switch (mod(I, 3))
    #case (0)
      sphere { P, 0.5 texture { Flat } }
    #break
    #else
      box { P - 0.4, P + 0.4 texture { Flat } }
  #end
#end

// Arrays of declared objects.
#declare Shapes = array[2] { sphere { 0, 0.4 }, cylinder { -0.4*y, 0.4*y, 0.3 } };
#for (J, 0, dimension_size(Shapes, 1) - 1)
  object { Shapes[J] translate <-1.5 + 3 * J, 0.4, -2.5> texture { Flat } }
#end
