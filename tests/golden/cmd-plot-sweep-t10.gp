set title 'T-10 personnel parachute'.': opening and snatch forces against a varied key'
set xlabel 'load.weight (lb)'
set ylabel 'force (lbf)'
$curve0 << EOD
200 474.92993 nan
250 584.24527 nan
300 687.43854 nan
EOD
$curve1 << EOD
200 949.08687 nan
250 1184.4484 nan
300 1410.1947 nan
EOD
$curve2 << EOD
200 1556.835 nan
250 1949.4921 nan
300 2331.4823 nan
EOD
$curve3 << EOD
200 2323.0906 nan
250 2901.1974 nan
300 3466.7981 nan
EOD
$curve4 << EOD
200 474.5137 nan
250 578.83038 nan
300 676.94772 nan
EOD
$curve5 << EOD
200 958.41497 nan
250 1186.0038 nan
300 1402.8796 nan
EOD
$curve6 << EOD
200 1575.716 nan
250 1959.8261 nan
300 2330.9468 nan
EOD
$curve7 << EOD
200 2346.1826 nan
250 2914.2303 nan
300 3467.3727 nan
EOD
$curve8 << EOD
200 466.50258 nan
250 561.7704 nan
300 650.99762 nan
EOD
$curve9 << EOD
200 960.23217 nan
250 1171.8189 nan
300 1371.6429 nan
EOD
$curve10 << EOD
200 1590.0229 nan
250 1954.2255 nan
300 2302.1138 nan
EOD
$curve11 << EOD
200 2364.3133 nan
250 2909.4526 nan
300 3435.2461 nan
EOD
set yrange [0:3987.48]
set tmargin 6.6
set title offset 0,2.6
set label '↑ line strength Z P'."'".' = 11250 lbf (nominal) (above the chart)' at graph 0, graph 1 offset 0,2.3 left front
set label '↑ Z P'."'".' / design factor 1.5 = 7500 lbf (nominal) (above the chart)' at graph 0, graph 1 offset 0,1.0 left front
set terminal svg size 1000,940 font 'DejaVu Sans,16' noenhanced
set grid
set key at screen 0.5, screen 0.0106 center bottom horizontal box noopaque maxcols 2
set bmargin 11
plot $curve0 using 1:2 with linespoints lw 2.5 lc rgb '#0072B2' dt 1 pt 7 ps 1.3 title 'F_o, '.'6500 ft, 60 kt', $curve1 using 1:2 with linespoints lw 2.5 lc rgb '#D55E00' dt (16,5) pt 5 ps 1.3 title 'F_o, '.'6500 ft, 90 kt', $curve2 using 1:2 with linespoints lw 2.5 lc rgb '#009E73' dt (16,4,4,4) pt 9 ps 1.3 title 'F_o, '.'6500 ft, 120 kt', $curve3 using 1:2 with linespoints lw 2.5 lc rgb '#CC79A7' dt (8,4,2,4,2,4) pt 11 ps 1.3 title 'F_o, '.'6500 ft, 150 kt', $curve4 using 1:2 with linespoints lw 2.5 lc rgb '#E69F00' dt (24,6) pt 13 ps 1.3 title 'F_o, '.'11500 ft, 60 kt', $curve5 using 1:2 with linespoints lw 2.5 lc rgb '#56B4E9' dt 1 pt 7 ps 1.3 title 'F_o, '.'11500 ft, 90 kt', $curve6 using 1:2 with linespoints lw 2.5 lc rgb '#000000' dt (16,5) pt 5 ps 1.3 title 'F_o, '.'11500 ft, 120 kt', $curve7 using 1:2 with linespoints lw 2.5 lc rgb '#0072B2' dt (16,4,4,4) pt 9 ps 1.3 title 'F_o, '.'11500 ft, 150 kt', $curve8 using 1:2 with linespoints lw 2.5 lc rgb '#D55E00' dt (8,4,2,4,2,4) pt 11 ps 1.3 title 'F_o, '.'20000 ft, 60 kt', $curve9 using 1:2 with linespoints lw 2.5 lc rgb '#009E73' dt (24,6) pt 13 ps 1.3 title 'F_o, '.'20000 ft, 90 kt', $curve10 using 1:2 with linespoints lw 2.5 lc rgb '#CC79A7' dt 1 pt 7 ps 1.3 title 'F_o, '.'20000 ft, 120 kt', $curve11 using 1:2 with linespoints lw 2.5 lc rgb '#E69F00' dt (16,5) pt 5 ps 1.3 title 'F_o, '.'20000 ft, 150 kt'
exit 0
--- stderr
