# included by include_cycle.dat
INCLUDE include_cycle.dat
