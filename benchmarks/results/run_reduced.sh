#!/bin/sh
# Reduced chapter-6 run (the full 50 x 100 s does not fit the session); see README_section.md.
export IGMP_CACHE_DIR=/work/main/build/bench
B=/tmp/bench/thesis_tables
$B --runs 5 --time-limit 10 --tables main,phases,geometry --csv main.csv --markdown main.md > main.out 2> main.err
echo main rc $? >> status.txt
$B --runs 5 --time-limit 5 --tables core --csv core.csv --markdown core.md > core.out 2> core.err
echo core rc $? >> status.txt
