gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter m = mass in kg/m, positive;
        family v[j in 1..=2]: in_plane { parity even; phi = sin(pi*s/l); }
        family w[k in 1..=2]: out_of_plane { parity even; phi = sin(pi*s/L); theta = 0; }
        entry M[i in in_plane, j in in_plane] = m*int(phi[i]*phi[j]);
    }
    kernel k = [v1; w1];
}
fn main() {}
