set title 'T-10 personnel parachute'.': opening and snatch forces'
set xlabel 'launch speed V_o (kt, true airspeed)'."\n".'lines: the method between the cases, points: the file'."'".'s cases'
set ylabel 'force (lbf)'
$s0a0 << EOD
90 1184.4484 nan
EOD
$s0a1 << EOD
90 1186.0038 nan
EOD
$s0a2 << EOD
90 1171.8189 nan
EOD
$s0c0 << EOD
90 1184.4484 nan 6500
EOD
$s0c1 << EOD
90 1186.0038 nan 11500
EOD
$s0c2 << EOD
90 1171.8189 nan 20000
EOD
set yrange [0:1363.9]
set tmargin 6.6
set title offset 0,2.6
set label '↑ line strength Z P'."'".' = 11250 lbf (above the chart)' at graph 0, graph 1 offset 0,2.3 left front
set label '↑ Z P'."'".' / design factor 1.5 = 7500 lbf (above the chart)' at graph 0, graph 1 offset 0,1.0 left front
set xrange [81:99]
set terminal svg size 1100,882 font 'DejaVu Sans,18' noenhanced
set grid
set key at screen 0.5, screen 0.0125 center bottom horizontal box noopaque maxcols 2
set bmargin 8
plot $s0a0 using 1:2 with lines lw 2.5 lc rgb '#0072B2' dt 1 notitle, $s0c0 using 1:2 with points pt 7 ps 1.3 lc rgb '#0072B2' notitle, keyentry with linespoints lw 2.5 lc rgb '#0072B2' dt 1 pt 7 ps 1.3 title 'F_o, release at 6500 ft', $s0a1 using 1:2 with lines lw 2.5 lc rgb '#D55E00' dt (16,5) notitle, $s0c1 using 1:2 with points pt 5 ps 1.3 lc rgb '#D55E00' notitle, keyentry with linespoints lw 2.5 lc rgb '#D55E00' dt (16,5) pt 5 ps 1.3 title 'F_o, release at 11500 ft', $s0a2 using 1:2 with lines lw 2.5 lc rgb '#009E73' dt (16,4,4,4) notitle, $s0c2 using 1:2 with points pt 9 ps 1.3 lc rgb '#009E73' notitle, keyentry with linespoints lw 2.5 lc rgb '#009E73' dt (16,4,4,4) pt 9 ps 1.3 title 'F_o, release at 20000 ft'
exit 0
--- stderr
