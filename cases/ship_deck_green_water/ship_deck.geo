// The fore part of a ship for the green-water case (metres; x aft, y across, z up):
// a hull block whose bow points at the oncoming water (-x), its deck at z = 0.15,
// and a deckhouse on the deck whose front wall (x = 0.6) the probes sit on.
// Build the STEP and STL:  gmsh ship_deck.geo -0 -o ship_deck.step
//                          gmsh ship_deck.geo -2 -o ship_deck.stl
SetFactory("OpenCASCADE");
deck_z = 0.15;    // freeboard above the tank floor
width = 0.3;      // the tank's width: the hull spans it, so the water must go over the deck
bow = 0.15;       // length of the pointed bow
aft = 1.1;        // the hull runs through the tank's end wall (x = 1.0); the case trims it there
Point(1) = {0, width / 2, 0};
Point(2) = {bow, 0, 0};
Point(3) = {aft, 0, 0};
Point(4) = {aft, width, 0};
Point(5) = {bow, width, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
hull[] = Extrude {0, 0, deck_z} { Surface{1}; };
// Deckhouse: 0.2 m long, 0.2 m wide (centred), 0.2 m high, its front at x = 0.6.
Box(10) = {0.6, 0.05, 0.0, 0.2, 0.2, deck_z + 0.2};
BooleanUnion{ Volume{hull[1]}; Delete; }{ Volume{10}; Delete; }
Mesh.MeshSizeMax = 0.04;
