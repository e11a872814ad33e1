defaults: &d {mach: 0.8, alpha_deg: 1.25}
a: *d
b: [*d, *d]
list: &l [1, 2, 3]
c: {x: *l, y: *l}
