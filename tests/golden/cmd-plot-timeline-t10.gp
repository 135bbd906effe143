set title 'T-10 personnel parachute'.': speeds of load and canopy'.', case 6500 ft, 60 kt'
set xlabel 'time since release (s)'
set ylabel 'speed (ft/s)'
set yrange [0:*]
$events << EOD
0 101.26859 101.26859
1.8785706 89.142349 89.142349
4.348771 nan nan
80.138494 19.791602 19.791602
EOD
set datafile missing 'NaN'
set terminal svg size 1000,775 font 'DejaVu Sans,16' noenhanced
set grid
set key at screen 0.5, screen 0.0129 center bottom horizontal box noopaque maxcols 1
set bmargin 7
plot $events using 1:2 with points pt 7 ps 1.2 title 'load (primary body), at the events the method models', $events using 1:3 with points pt 5 ps 1.2 title 'pack and canopy'
exit 0
--- stderr
