#!/bin/sh
# The studies behind the paper's Figs. 8-10 as maps (docs/cli.md `gallop map`): where the cable
# gallops over the sag, for the symmetric and the antisymmetric trial sets (Fig. 8), and over
# the section's rotation theta0 for the CS1-like section at two sags (Fig. 9) and the CS2-like
# section at two sags (Fig. 10), each with the circulatory matrix H and with it neglected.
#
#   examples/paper/maps.sh [OUT]      (default OUT: out/paper-maps; GALLOP: the binary to run)
#
# Each map goes to OUT/NAME/ as map.json, map.csv and map.svg. Two of the pictures are in the
# README (docs/figures/map-*.svg; tests/figures.rs checks they are what this script draws).
set -eu
cd "$(dirname "$0")/../.."
out=${1:-out/paper-maps}
gallop=${GALLOP:-target/release/gallop}
[ -x "$gallop" ] || cargo build --release --quiet
map() {
    name=$1
    shift
    "$gallop" map "$@" --out "$out/$name" > /dev/null
    echo "$out/$name/map.svg"
}
map fig8-sym-sag examples/paper/fig8-cs1-d6.18-sym.toml --vary sag --from 1.5 --to 15
map fig8-anti-sag examples/paper/fig8-cs1-d6.18-anti.toml --vary sag --from 1.5 --to 15
map fig9-cs1-d3-theta0 examples/paper/fig9-left-cs1-d3.toml --vary theta0_deg --from -10 --to 10
map fig9-cs1-d6.18-theta0 examples/paper/fig6-7-cs1-basic.toml --vary theta0_deg --from -10 --to 10
map fig10-cs2-d6.18-theta0 examples/paper/fig10-left-cs2-theta-47.toml --vary theta0_deg --from -60 --to -30
map fig10-cs2-d3-theta0 examples/paper/fig10-right-cs2-d3-theta-47.toml --vary theta0_deg --from -60 --to -30
