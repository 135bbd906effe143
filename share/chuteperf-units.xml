<?xml version="1.0" encoding="UTF-8"?>
<!--
  chuteperf's unit database: a part of the udunits2 database (UCAR/Unidata,
  udunits-2, /usr/share/xml/udunits), chosen and written by
  scripts/units_db.py; the definitions are udunits2's, unchanged.
  Copyright UCAR/Unidata; udunits-2 is distributed under its own
  BSD-style licence (/usr/share/doc/libudunits2-0/copyright).
-->
<unit-system>
    <prefix>
        <value>1e6</value>
        <name>mega</name>
        <symbol>M</symbol>
    </prefix>
    <prefix>
        <value>1e3</value>
        <name>kilo</name>
        <symbol>k</symbol>
    </prefix>
    <prefix>
        <value>100</value>
        <name>hecto</name>
        <symbol>h</symbol>
    </prefix>
    <prefix>
        <value>10</value>
        <name>deka</name>
        <symbol>da</symbol>
    </prefix>
    <prefix>
        <value>.1</value>
        <name>deci</name>
        <symbol>d</symbol>
    </prefix>
    <prefix>
        <value>.01</value>
        <name>centi</name>
        <symbol>c</symbol>
    </prefix>
    <prefix>
        <value>1e-3</value>
        <name>milli</name>
        <symbol>m</symbol>
    </prefix>
    <unit>
        <base />
        <name>
            <singular>meter</singular>
        </name>
        <symbol>m</symbol>
        <aliases>
            <name>
                <singular>metre</singular>
            </name>
        </aliases>
        <definition>The meter is the length of the path travelled by light in vacuum during a time interval of 1/299 792 458 of a second.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>kilogram</singular>
        </name>
        <symbol>kg</symbol>
        <definition> The kilogram is the unit of mass; it is equal to the mass of the international prototype of the kilogram.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>second</singular>
        </name>
        <symbol>s</symbol>
        <definition>The second is the duration of 9 192 631 770 periods of the radiation corresponding to the transition between the two hyperfine levels of the ground state of the cesium 133 atom.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>ampere</singular>
        </name>
        <symbol>A</symbol>
        <definition>The ampere is that constant current which, if maintained in two straight parallel conductors of infinite length, of negligible circular cross-section, and placed 1 meter apart in vacuum, would produce between these conductors a force equal to 2e-7 newton per meter of length.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>kelvin</singular>
        </name>
        <symbol>K</symbol>
        <definition>The kelvin, unit of thermodynamic temperature, is the fraction 1/273.16 of the thermodynamic temperature of the triple point of water.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>mole</singular>
        </name>
        <symbol>mol</symbol>
        <definition>The mole is the amount of substance of a system which contains as many elementary entities as there are atoms in 0.012 kilogram of carbon 12. When the mole is used, the elementary entities must be specified and may be atoms, molecules, ions, electrons, other particles, or specified groups of such particles.</definition>
    </unit>
    <unit>
        <base />
        <name>
            <singular>candela</singular>
        </name>
        <symbol>cd</symbol>
        <definition>The candela is the luminous intensity, in a given direction, of a source that emits monochromatic radiation of frequency 540e12 hertz and that has a radiant intensity in that direction of 1/683 watt per steradian.</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <dimensionless />
        <name>
            <singular>radian</singular>
        </name>
        <symbol>rad</symbol>
        <definition>standard unit of angular measure, an angle that creates an arc in a circle equal in length to that circle's radius (roughly 57.3 degrees); as a ratio of two lengths, it has no dimension</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>rad^2</def>
        <name>
            <singular>steradian</singular>
        </name>
        <symbol>sr</symbol>
        <definition>standard unit of solid angle measure, it is the solid angle which cuts out an area on a sphere that is the square of the sphere's radius; as a ratio of two areas, it has no dimension</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>1/s</def>
        <name>
            <singular>hertz</singular>
        </name>
        <symbol>Hz</symbol>
        <definition>unit of frequency meaning one cycle per second</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>1e-3 kg</def>
        <name>
            <singular>gram</singular>
        </name>
        <symbol>g</symbol>
        <definition>unit of mass equal to one thousandth of a kilogram</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>m.kg/s^2</def>
        <name>
            <singular>newton</singular>
        </name>
        <symbol>N</symbol>
        <definition>unit of force; the amount needed to accelerate 1 kilogram of mass at the rate of 1 metre per second squared</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>s.A</def>
        <name>
            <singular>coulomb</singular>
        </name>
        <symbol>C</symbol>
        <definition>standard unit of electric charge, the quantity of electricity transported in one second by a current of one ampere</definition>
    </unit>
    <unit>
        <comment>SI derived unit</comment>
        <def>K @ 273.15</def>
        <name>
            <singular>degree_Celsius</singular>
            <plural>degrees_Celsius</plural>
        </name>
        <symbol comment="DEGREE SIGN">°C</symbol>
        <definition>unit (and scale) of temperature, with same magnitude as the kelvin and a zero-point offset of 273.15</definition>
    </unit>
    <unit>
        <def>60 s</def>
        <name>
            <singular>minute</singular>
        </name>
        <symbol>min</symbol>
        <definition>period of time equal to 60 seconds</definition>
    </unit>
    <unit>
        <def>60 min</def>
        <name>
            <singular>hour</singular>
        </name>
        <symbol>h</symbol>
        <aliases>
            <symbol>hr</symbol>
        </aliases>
        <definition>period of time equal to 60 minutes</definition>
    </unit>
    <unit>
        <comment>This "unit" is useful in the definition of subsequent units.</comment>
        <def>3.141592653589793238462643383279</def>
        <aliases>
            <name>
                <singular>pi</singular>
                <noplural />
            </name>
            <symbol comment="GREEK SMALL LETTER PI">π</symbol>
        </aliases>
        <definition>mathematical constant equal to the ratio of a circle's circumference to its diameter</definition>
    </unit>
    <unit>
        <def>(pi/180) rad</def>
        <name>
            <singular>arc_degree</singular>
        </name>
        <symbol comment="DEGREE SIGN">°</symbol>
        <aliases>
            <name>
                <singular>angular_degree</singular>
            </name>
            <name>
                <singular>degree</singular>
            </name>
            <name>
                <singular>arcdeg</singular>
            </name>
        </aliases>
        <definition>measurement of a plane angle representing 1/360 of a full rotation</definition>
    </unit>
    <unit>
        <def>°/60</def>
        <name>
            <singular>arc_minute</singular>
        </name>
        <symbol>'</symbol>
        <symbol comment="PRIME">′</symbol>
        <aliases>
            <name>
                <singular>angular_minute</singular>
            </name>
            <name>
                <singular>arcminute</singular>
            </name>
            <name>
                <singular>arcmin</singular>
            </name>
        </aliases>
        <definition>measurement of a plane angle equal to 1/60 arc degree</definition>
    </unit>
    <unit>
        <def>'/60</def>
        <name>
            <singular>arc_second</singular>
        </name>
        <symbol>"</symbol>
        <symbol comment="DOUBLE PRIME">″</symbol>
        <aliases>
            <name>
                <singular>angular_second</singular>
            </name>
            <name>
                <singular>arcsecond</singular>
            </name>
            <name>
                <singular>arcsec</singular>
            </name>
        </aliases>
        <definition>measurement of a plane angle equal to 1/60 arc minute</definition>
    </unit>
    <unit>
        <comment>Unit is temporarily accepted for use with the SI.</comment>
        <def>1852 m</def>
        <aliases>
            <name>
                <singular>nautical_mile</singular>
            </name>
        </aliases>
        <definition>unit of distance at sea, set at 1852 meters (approximately one minute of arc measured along any meridian)</definition>
    </unit>
    <unit>
        <comment>Unit is temporarily accepted for use with the SI.</comment>
        <def>nautical_mile/hour</def>
        <aliases>
            <name>
                <singular>international_knot</singular>
            </name>
            <name>
                <singular>knot_international</singular>
            </name>
            <name>
                <singular>knot</singular>
            </name>
        </aliases>
        <definition>derived unit of speed at sea</definition>
    </unit>
    <unit>
        <comment>Unit is temporarily accepted for use with the SI.</comment>
        <def>2.58e-4 C/kg</def>
        <aliases>
            <name>
                <singular>roentgen</singular>
            </name>
            <symbol>R</symbol>
        </aliases>
        <definition>unit of ionizing radiation, the amount producing one electrostatic unit of positive or negative ionic charge in one cubic centimeter of air under standard conditions; rarely used</definition>
    </unit>
    <unit>
        <comment>Synonym for SI unit</comment>
        <def>s</def>
        <aliases>
            <name>
                <singular>sec</singular>
            </name>
        </aliases>
        <definition>unit of time, synonym for second</definition>
    </unit>
    <unit>
        <comment>Synonym for SI unit</comment>
        <def>degree_Celsius</def>
        <aliases>
            <symbol comment="DEGREE CELSIUS">℃</symbol>
            <name>
                <singular>celsius</singular>
            </name>
            <name>
                <singular>degree_C</singular>
                <plural>degrees_C</plural>
            </name>
            <name>
                <singular>degreeC</singular>
                <plural>degreesC</plural>
            </name>
            <name>
                <singular>deg_C</singular>
                <plural>degs_C</plural>
            </name>
            <name>
                <singular>degC</singular>
                <plural>degsC</plural>
            </name>
        </aliases>
        <definition>unit of temperature, synonym for 'K @ 273.15' (degree_Celsius)</definition>
    </unit>
    <unit>
        <comment>Synonym for SI unit</comment>
        <def>knot</def>
        <aliases>
            <symbol>kt</symbol>
            <symbol>kts</symbol>
        </aliases>
        <definition>unit of speed, synonym for nautical_mile/hour</definition>
    </unit>
    <unit>
        <comment>Constant</comment>
        <def>0.01</def>
        <aliases>
            <name>
                <singular>percent</singular>
            </name>
            <noplural />
            <symbol>%</symbol>
        </aliases>
        <definition>number of parts per hundred</definition>
    </unit>
    <unit>
        <comment>Constant</comment>
        <def>1e-6</def>
        <aliases>
            <symbol>ppm</symbol>
            <symbol>ppmv</symbol>
        </aliases>
        <definition>parts per million</definition>
    </unit>
    <unit>
        <def>2 pi rad</def>
        <aliases>
            <name>
                <singular>circle</singular>
            </name>
            <name>
                <singular>cycle</singular>
            </name>
            <name>
                <singular>turn</singular>
            </name>
            <name>
                <singular>revolution</singular>
            </name>
            <name>
                <singular>rotation</singular>
            </name>
        </aliases>
        <definition>unit of angle in a plane signifying a full 360-degree circle</definition>
    </unit>
    <unit>
        <def>4.5359237e-1 kg</def>
        <aliases>
            <name>
                <singular>avoirdupois_pound</singular>
            </name>
            <name>
                <singular>pound</singular>
            </name>
            <symbol>lb</symbol>
        </aliases>
        <definition>unit of mass in avoirdupois system of weights (a system commonly used in United States)</definition>
    </unit>
    <unit>
        <def>2.54 cm</def>
        <aliases>
            <name>
                <singular>international_inch</singular>
            </name>
            <name>
                <singular>inch</singular>
            </name>
            <symbol>in</symbol>
        </aliases>
        <definition>unit of length equal to 25.4 mm by definition, used in imperial and US customary systems</definition>
    </unit>
    <unit>
        <def>12 international_inches</def>
        <aliases>
            <name>
                <singular>international_foot</singular>
                <plural>international_feet</plural>
            </name>
            <name>
                <singular>foot</singular>
                <plural>feet</plural>
            </name>
            <symbol>ft</symbol>
        </aliases>
        <definition>unit of length equal to 12 international inches, in the imperial and US customary systems; primarily used in the United States</definition>
    </unit>
    <unit>
        <def>3 international_feet</def>
        <aliases>
            <name>
                <singular>international_yard</singular>
            </name>
            <name>
                <singular>yard</singular>
            </name>
            <symbol>yd</symbol>
        </aliases>
        <definition>unit of length equal to 3 international feet, in the imperial and US customary systems; primarily used in the United States</definition>
    </unit>
    <unit>
        <def>5280 international_feet</def>
        <aliases>
            <name>
                <singular>international_mile</singular>
            </name>
            <name>
                <singular>mile</singular>
            </name>
            <symbol>mi</symbol>
        </aliases>
        <definition>unit of length equal to 5280 feet, equal to 12 international inches, in the imperial and US customary systems; primarily used in the United States and other smaller countries with ties to the US or United Kingdom</definition>
    </unit>
    <unit>
        <comment>exact</comment>
        <def>rotation/minute</def>
        <aliases>
            <symbol>rpm</symbol>
        </aliases>
        <definition>unit of angular velocity measuring the angular distance covered by a rotating object, divided by the amount of time used to cover that distance; measured perpendicular to the plane of rotation, with direction usually indicated by the right-hand rule</definition>
    </unit>
    <unit>
        <comment>exact</comment>
        <def>9.806650 N</def>
        <aliases>
            <name>
                <singular>force_kilogram</singular>
            </name>
            <name>
                <singular>kilogram_force</singular>
                <plural>kilograms_force</plural>
            </name>
            <symbol>kgf</symbol>
        </aliases>
        <definition>unit of force, equal to the magnitude of the force exerted by one kilogram of mass in a 9.80665 m/s2 gravitational field</definition>
    </unit>
    <unit>
        <comment>exact</comment>
        <def>4.4482216152605 N</def>
        <aliases>
            <name>
                <singular>force_pound</singular>
            </name>
            <name>
                <singular>pound_force</singular>
                <plural>pounds_force</plural>
            </name>
            <symbol>lbf</symbol>
        </aliases>
        <definition>unit of force, equal to the magnitude of the force exerted by one pound of mass in a 9.80665 m/s2 gravitational field</definition>
    </unit>
    <unit>
        <comment>exact</comment>
        <def>1000 lbf</def>
        <aliases>
            <name>
                <singular>kip</singular>
            </name>
        </aliases>
        <definition>unit of force, equal to the magnitude of the force exerted by one thousand pounds of mass in a 9.80665 m/s2 gravitational field</definition>
    </unit>
    <unit>
        <def>1.602176487e-19 C</def>
        <aliases>
            <symbol>e</symbol>
        </aliases>
        <definition>unit of electricity/magnetism</definition>
    </unit>
    <unit>
        <def>K/1.8</def>
        <aliases>
            <symbol comment="DEGREE SIGN">°R</symbol>
            <name>
                <singular>degree_rankine</singular>
                <plural>degrees_rankine</plural>
            </name>
            <name>
                <singular>degreeR</singular>
                <plural>degreesR</plural>
            </name>
            <name>
                <singular>degree_R</singular>
                <plural>degrees_R</plural>
            </name>
            <name>
                <singular>degR</singular>
                <plural>degsR</plural>
            </name>
            <name>
                <singular>deg_R</singular>
                <plural>degs_R</plural>
            </name>
        </aliases>
        <definition>unit of thermodynamic temperature</definition>
    </unit>
    <unit>
        <def>°R @ 459.67</def>
        <aliases>
            <symbol comment="DEGREE SIGN">°F</symbol>
            <symbol comment="DEGREE FAHRENHEIT">℉</symbol>
            <name>
                <singular>fahrenheit</singular>
            </name>
            <name>
                <singular>degree_fahrenheit</singular>
                <plural>degrees_fahrenheit</plural>
            </name>
            <name>
                <singular>degreeF</singular>
                <plural>degreesF</plural>
            </name>
            <name>
                <singular>degree_F</singular>
                <plural>degrees_F</plural>
            </name>
            <name>
                <singular>degF</singular>
                <plural>degsF</plural>
            </name>
            <name>
                <singular>deg_F</singular>
                <plural>degs_F</plural>
            </name>
        </aliases>
        <definition>unit of thermodynamic temperature</definition>
    </unit>
    <unit>
        <def>1</def>
        <aliases>
            <name>
                <singular>count</singular>
            </name>
        </aliases>
        <definition />
    </unit>
</unit-system>
