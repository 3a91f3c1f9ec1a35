set terminal pngcairo size 1200,650 noenhanced font 'DejaVu Sans,11'
set output 'Calibration/Tractor/slip_vs_pull_game_stand.png'
set title 'F21 (silt loam): rear slip, game path against the test stand'
set xlabel 'drawbar pull [kN]'
set ylabel 'rear wheel slip [%]'
set grid
set key left top
set key outside right
set xrange [0:18]
plot 'Calibration/Tractor/soil_weather_slips.dat' index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 title 'dry: game', 'Calibration/Tractor/soil_weather_slips.dat' index 0 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 1 title 'dry: stand', 'Calibration/Tractor/soil_weather_slips.dat' index 1 using 1:2 with linespoints lw 2 pt 7 lc 2 title 'field capacity: game', 'Calibration/Tractor/soil_weather_slips.dat' index 1 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 2 title 'field capacity: stand', 'Calibration/Tractor/soil_weather_slips.dat' index 2 using 1:2 with linespoints lw 2 pt 7 lc 3 title 'wet: game', 'Calibration/Tractor/soil_weather_slips.dat' index 2 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 3 title 'wet: stand', 'Calibration/Tractor/soil_weather_slips.dat' index 3 using 1:2 with linespoints lw 2 pt 7 lc 4 title 'saturated: game', 'Calibration/Tractor/soil_weather_slips.dat' index 3 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 4 title 'saturated: stand', 'Calibration/Tractor/soil_weather_slips.dat' index 4 using 1:2 with linespoints lw 2 pt 7 lc 5 title 'tilled: game', 'Calibration/Tractor/soil_weather_slips.dat' index 4 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 5 title 'tilled: stand', 'Calibration/Tractor/soil_weather_slips.dat' index 5 using 1:2 with linespoints lw 2 pt 7 lc 6 title 'compacted after passes: game', 'Calibration/Tractor/soil_weather_slips.dat' index 5 using 1:3 with linespoints lw 2 pt 6 dt 2 lc 6 title 'compacted after passes: stand'

