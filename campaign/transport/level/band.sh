#!/usr/bin/env bash
# The stand-in for King (1991) as a band (issue 34): Ribberink (1998) with Swart's f_w for
# the King pulse (`surfdem formula half-sine-transport`, spec/transport-laws.md) at the
# Fig. 3.3 U_max, for skin roughness k_s = D50, 2 D50 and 2.5 D50, in seawater (the
# model's fluid) and fresh water at 20 C (King's), D = 1.1 mm, T = 5 s. Writes band.csv.
#   bash campaign/transport/level/band.sh BINARY
set -eu
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
out=$here/band.csv
echo "u_max_m_s,roughness_ratio,water,transport_kg_m" > "$out.part"
for u in 0.6 0.7 0.8 0.9 1.0 1.1 1.2; do
  for ks in 1 2 2.5; do
    for w in sea fresh; do
      if [ $w = sea ]; then rho=1024.76; else rho=998.2; fi
      q=$("$bin" formula half-sine-transport --u-max $u --roughness-ratio $ks --fluid-density $rho |
          python3 -c "import json,sys; print(json.load(sys.stdin)['transport_kg_m'])")
      echo "$u,$ks,$w,$q" >> "$out.part"
    done
  done
done
mv "$out.part" "$out"
