#!/bin/bash
# Prints the convergence runs of docs/convergence.md (one line per run). Run from the project root
# after a Release build; takes about 2 minutes.
cd "$(dirname "$0")/.."
cli=./build/app/catenaria-cli
for speed in 250 300; do
for s in "implicit 1.0 0.002" "implicit 0.5 0.001" "implicit 0.5 0.0005" "implicit 0.25 0.0005" "implicit 0.25 0.00025" "implicit 0.125 0.00025" "explicit 0.5 0" "explicit 0.25 0" "explicit 0.125 0"; do
  set -- $s
  if [ "$3" = "0" ]; then st=""; else st="--step $3"; fi
  $cli validate en50318-2002 --speed $speed --integrator $1 --element $2 $st --json > /tmp/catenaria_conv_${speed}_$1_$2_$3.json
  python3 -c "
import json,sys
d=json.load(open('/tmp/catenaria_conv_${speed}_$1_$2_$3.json'))['cases'][0]
m={x['name']:x['value'] for x in d['metrics']}
print('$speed', d['integrator'], d['element_m'], round(d['time_step_s']*1e3,4), d['dofs'], int(d['steps']), round(d['wall_s'],2), ' '.join('%s=%.3f'%(k,m[k]) for k in ['mean_N','sigma_N','stat_max_N','stat_min_N','max_N','min_N','uplift_mm']))
"
done; done
