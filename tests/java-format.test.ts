import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { checkJavaFormat, compileJavaFormat, formatDateTimeMs, javaDoubleToString, javaFixed, javaFormat, JavaFormatError, type JavaType, type JavaValue } from '../worker/kernel/java-format.js';

// Expected texts below were printed by OpenJDK 17.0.15 (String.format(Locale.ENGLISH, …), TZ=UTC).

const fromBits = (hex: string) => {
  const dv = new DataView(new ArrayBuffer(8));
  dv.setBigUint64(0, BigInt('0x' + hex));
  return dv.getFloat64(0);
};

describe('javaDoubleToString', () => {
  it.each([
    [2800000, '2800000.0'],
    [1.2674841e9, '1.2674841E9'],
    [0.009430489621172516, '0.009430489621172516'],
    [1e-4, '1.0E-4'],
    [0.001, '0.001'],
    [2e-3, '0.002'],
    [1e7, '1.0E7'],
    [9999999.999999998, '9999999.999999998'],
    [0.30000000000000004, '0.30000000000000004'],
    [-1.5, '-1.5'],
    [0, '0.0'],
    [-0, '-0.0'],
    [NaN, 'NaN'],
    [Infinity, 'Infinity'],
    [-Infinity, '-Infinity'],
    [5e-7, '5.0E-7'],
    [1.23456789012345680e17, '1.2345678901234568E17'],
    [2.82879384806159e17, '2.82879384806159008E17'], // integer path keeps "insignificant" digits
    [1e23, '9.999999999999999E22'], // strict interval ends: not the shortest
    [5e-324, '4.9E-324'], // E-form needs two digits
  ])('%s → %s', (x, text) => {
    expect(javaDoubleToString(x)).toBe(text);
  });

  // Values where Java 17 is not the shortest round-trip text (found by comparing with the JVM).
  it.each(
    `43951570bb9ef7db	3.7981110010891232E17
438fffffffffffff	2.88230376151711712E17
43abe1d824cda599	1.00456228068227802E18
43b102b23cdf73f0	1.22573802311489536E18
630000000000000	7.0515405307219905E-279
38e0000000000000	9.629649721936179E-35
7c60000000000000	1.2474001934591999E291
7be0000000000000	4.8726570056999995E288
44b52d02c7e14af6	9.999999999999999E22
2000000000000	2.781342323134002E-309
1430000000000000	1.9010915662951598E-211
10	7.9E-323
1	4.9E-324
200000	1.0361308E-317
20	1.58E-322
7fefffffffffffff	1.7976931348623157E308
10000000000000	2.2250738585072014E-308
fffffffffffff	2.225073858507201E-308`.split('\n').map((l) => l.split('\t') as [string, string]),
  )('bits %s → %s', (hex, text) => {
    expect(javaDoubleToString(fromBits(hex))).toBe(text);
  });

  it('reproduces every double of the Java traces', () => {
    let n = 0;
    for (const which of ['engine-on', 'engine-off-2012']) {
      const path = fileURLToPath(new URL(`./fixtures/traces/${which}.tsv`, import.meta.url));
      for (const line of readFileSync(path, 'utf8').split('\n').slice(1)) {
        const [, , , , type, ...rest] = line.split('\t');
        if (type !== 'double' && type !== 'double[]' && type !== 'double[][]') continue;
        for (const v of rest.join('\t').split(/[[\] ]+/)) {
          if (!/^-?(\d+\.\d+(E-?\d+)?|NaN|Infinity)$/.test(v)) continue; // skips null and '(omitted …)'
          n++;
          if (javaDoubleToString(Number(v)) !== v) expect(javaDoubleToString(Number(v))).toBe(v);
        }
      }
    }
    expect(n).toBeGreaterThan(30000);
  });
});

/** format, type, value as Java prints it, "=" + result or "!" + exception class */
const JAVA_CASES = String.raw`%f	double	-0.0	=-0.000000
%f	double	0.5	=0.500000
%f	double	-1234567.891	=-1234567.891000
%f	double	5.0E-7	=0.000001
%f	double	5.0E-7	=0.000001
%f	double	9.9999996	=10.000000
%f	double	9.999999999999999E22	=99999999999999990000000.000000
%f	double	NaN	=NaN
%f	double	-Infinity	=-Infinity
%f	double	2.79988171063125E7	=27998817.106313
%6.6f	double	-0.0	=-0.000000
%6.6f	double	0.5	=0.500000
%6.6f	double	-1234567.891	=-1234567.891000
%6.6f	double	5.0E-7	=0.000001
%6.6f	double	5.0E-7	=0.000001
%6.6f	double	9.9999996	=10.000000
%6.6f	double	9.999999999999999E22	=99999999999999990000000.000000
%6.6f	double	NaN	=   NaN
%6.6f	double	-Infinity	=-Infinity
%6.6f	double	2.79988171063125E7	=27998817.106313
%10.3f	double	-0.0	=    -0.000
%10.3f	double	0.5	=     0.500
%10.3f	double	-1234567.891	=-1234567.891
%10.3f	double	5.0E-7	=     0.000
%10.3f	double	5.0E-7	=     0.000
%10.3f	double	9.9999996	=    10.000
%10.3f	double	9.999999999999999E22	=99999999999999990000000.000
%10.3f	double	NaN	=       NaN
%10.3f	double	-Infinity	= -Infinity
%10.3f	double	2.79988171063125E7	=27998817.106
%-12.4f|	double	-0.0	=-0.0000     |
%-12.4f|	double	0.5	=0.5000      |
%-12.4f|	double	-1234567.891	=-1234567.8910|
%-12.4f|	double	5.0E-7	=0.0000      |
%-12.4f|	double	5.0E-7	=0.0000      |
%-12.4f|	double	9.9999996	=10.0000     |
%-12.4f|	double	9.999999999999999E22	=99999999999999990000000.0000|
%-12.4f|	double	NaN	=NaN         |
%-12.4f|	double	-Infinity	=-Infinity   |
%-12.4f|	double	2.79988171063125E7	=27998817.1063|
%+f	double	-0.0	=-0.000000
%+f	double	0.5	=+0.500000
%+f	double	-1234567.891	=-1234567.891000
%+f	double	5.0E-7	=+0.000001
%+f	double	5.0E-7	=+0.000001
%+f	double	9.9999996	=+10.000000
%+f	double	9.999999999999999E22	=+99999999999999990000000.000000
%+f	double	NaN	=NaN
%+f	double	-Infinity	=-Infinity
%+f	double	2.79988171063125E7	=+27998817.106313
% f	double	-0.0	=-0.000000
% f	double	0.5	= 0.500000
% f	double	-1234567.891	=-1234567.891000
% f	double	5.0E-7	= 0.000001
% f	double	5.0E-7	= 0.000001
% f	double	9.9999996	= 10.000000
% f	double	9.999999999999999E22	= 99999999999999990000000.000000
% f	double	NaN	=NaN
% f	double	-Infinity	=-Infinity
% f	double	2.79988171063125E7	= 27998817.106313
%,f	double	-0.0	=-0.000000
%,f	double	0.5	=0.500000
%,f	double	-1234567.891	=-1,234,567.891000
%,f	double	5.0E-7	=0.000001
%,f	double	5.0E-7	=0.000001
%,f	double	9.9999996	=10.000000
%,f	double	9.999999999999999E22	=99,999,999,999,999,990,000,000.000000
%,f	double	NaN	=NaN
%,f	double	-Infinity	=-Infinity
%,f	double	2.79988171063125E7	=27,998,817.106313
%(f	double	-0.0	=(0.000000)
%(f	double	0.5	=0.500000
%(f	double	-1234567.891	=(1234567.891000)
%(f	double	5.0E-7	=0.000001
%(f	double	5.0E-7	=0.000001
%(f	double	9.9999996	=10.000000
%(f	double	9.999999999999999E22	=99999999999999990000000.000000
%(f	double	NaN	=NaN
%(f	double	-Infinity	=(Infinity)
%(f	double	2.79988171063125E7	=27998817.106313
%012.3f	double	-0.0	=-0000000.000
%012.3f	double	0.5	=00000000.500
%012.3f	double	-1234567.891	=-1234567.891
%012.3f	double	5.0E-7	=00000000.000
%012.3f	double	5.0E-7	=00000000.000
%012.3f	double	9.9999996	=00000010.000
%012.3f	double	9.999999999999999E22	=99999999999999990000000.000
%012.3f	double	NaN	=         NaN
%012.3f	double	-Infinity	=   -Infinity
%012.3f	double	2.79988171063125E7	=27998817.106
%(,012.2f	double	-0.0	=(0000000.00)
%(,012.2f	double	0.5	=000000000.50
%(,012.2f	double	-1234567.891	=(1,234,567.89)
%(,012.2f	double	5.0E-7	=000000000.00
%(,012.2f	double	5.0E-7	=000000000.00
%(,012.2f	double	9.9999996	=000000010.00
%(,012.2f	double	9.999999999999999E22	=99,999,999,999,999,990,000,000.00
%(,012.2f	double	NaN	=         NaN
%(,012.2f	double	-Infinity	=  (Infinity)
%(,012.2f	double	2.79988171063125E7	=27,998,817.11
%.0f	double	-0.0	=-0
%.0f	double	0.5	=1
%.0f	double	-1234567.891	=-1234568
%.0f	double	5.0E-7	=0
%.0f	double	5.0E-7	=0
%.0f	double	9.9999996	=10
%.0f	double	9.999999999999999E22	=99999999999999990000000
%.0f	double	NaN	=NaN
%.0f	double	-Infinity	=-Infinity
%.0f	double	2.79988171063125E7	=27998817
%#.0f	double	-0.0	=-0.
%#.0f	double	0.5	=1.
%#.0f	double	-1234567.891	=-1234568.
%#.0f	double	5.0E-7	=0.
%#.0f	double	5.0E-7	=0.
%#.0f	double	9.9999996	=10.
%#.0f	double	9.999999999999999E22	=99999999999999990000000.
%#.0f	double	NaN	=NaN
%#.0f	double	-Infinity	=-Infinity
%#.0f	double	2.79988171063125E7	=27998817.
%e	double	-0.0	=-0.000000e+00
%e	double	0.5	=5.000000e-01
%e	double	-1234567.891	=-1.234568e+06
%e	double	5.0E-7	=5.000000e-07
%e	double	5.0E-7	=5.000000e-07
%e	double	9.9999996	=1.000000e+01
%e	double	9.999999999999999E22	=1.000000e+23
%e	double	NaN	=NaN
%e	double	-Infinity	=-Infinity
%e	double	2.79988171063125E7	=2.799882e+07
%E	double	-0.0	=-0.000000E+00
%E	double	0.5	=5.000000E-01
%E	double	-1234567.891	=-1.234568E+06
%E	double	5.0E-7	=5.000000E-07
%E	double	5.0E-7	=5.000000E-07
%E	double	9.9999996	=1.000000E+01
%E	double	9.999999999999999E22	=1.000000E+23
%E	double	NaN	=NAN
%E	double	-Infinity	=-INFINITY
%E	double	2.79988171063125E7	=2.799882E+07
%+.2e	double	-0.0	=-0.00e+00
%+.2e	double	0.5	=+5.00e-01
%+.2e	double	-1234567.891	=-1.23e+06
%+.2e	double	5.0E-7	=+5.00e-07
%+.2e	double	5.0E-7	=+5.00e-07
%+.2e	double	9.9999996	=+1.00e+01
%+.2e	double	9.999999999999999E22	=+1.00e+23
%+.2e	double	NaN	=NaN
%+.2e	double	-Infinity	=-Infinity
%+.2e	double	2.79988171063125E7	=+2.80e+07
%012.3e	double	-0.0	=-000.000e+00
%012.3e	double	0.5	=0005.000e-01
%012.3e	double	-1234567.891	=-001.235e+06
%012.3e	double	5.0E-7	=0005.000e-07
%012.3e	double	5.0E-7	=0005.000e-07
%012.3e	double	9.9999996	=0001.000e+01
%012.3e	double	9.999999999999999E22	=0001.000e+23
%012.3e	double	NaN	=         NaN
%012.3e	double	-Infinity	=   -Infinity
%012.3e	double	2.79988171063125E7	=0002.800e+07
%(e	double	-0.0	=(0.000000e+00)
%(e	double	0.5	=5.000000e-01
%(e	double	-1234567.891	=(1.234568e+06)
%(e	double	5.0E-7	=5.000000e-07
%(e	double	5.0E-7	=5.000000e-07
%(e	double	9.9999996	=1.000000e+01
%(e	double	9.999999999999999E22	=1.000000e+23
%(e	double	NaN	=NaN
%(e	double	-Infinity	=(Infinity)
%(e	double	2.79988171063125E7	=2.799882e+07
%g	double	-0.0	=-0.00000
%g	double	0.5	=0.500000
%g	double	-1234567.891	=-1.23457e+06
%g	double	5.0E-7	=5.00000e-07
%g	double	5.0E-7	=5.00000e-07
%g	double	9.9999996	=10.0000
%g	double	9.999999999999999E22	=1.00000e+23
%g	double	NaN	=NaN
%g	double	-Infinity	=-Infinity
%g	double	2.79988171063125E7	=2.79988e+07
%G	double	-0.0	=-0.00000
%G	double	0.5	=0.500000
%G	double	-1234567.891	=-1.23457E+06
%G	double	5.0E-7	=5.00000E-07
%G	double	5.0E-7	=5.00000E-07
%G	double	9.9999996	=10.0000
%G	double	9.999999999999999E22	=1.00000E+23
%G	double	NaN	=NAN
%G	double	-Infinity	=-INFINITY
%G	double	2.79988171063125E7	=2.79988E+07
%.3g	double	-0.0	=-0.00
%.3g	double	0.5	=0.500
%.3g	double	-1234567.891	=-1.23e+06
%.3g	double	5.0E-7	=5.00e-07
%.3g	double	5.0E-7	=5.00e-07
%.3g	double	9.9999996	=10.0
%.3g	double	9.999999999999999E22	=1.00e+23
%.3g	double	NaN	=NaN
%.3g	double	-Infinity	=-Infinity
%.3g	double	2.79988171063125E7	=2.80e+07
%12.4g	double	-0.0	=      -0.000
%12.4g	double	0.5	=      0.5000
%12.4g	double	-1234567.891	=  -1.235e+06
%12.4g	double	5.0E-7	=   5.000e-07
%12.4g	double	5.0E-7	=   5.000e-07
%12.4g	double	9.9999996	=       10.00
%12.4g	double	9.999999999999999E22	=   1.000e+23
%12.4g	double	NaN	=         NaN
%12.4g	double	-Infinity	=   -Infinity
%12.4g	double	2.79988171063125E7	=   2.800e+07
%s	double	-0.0	=-0.0
%s	double	0.5	=0.5
%s	double	-1234567.891	=-1234567.891
%s	double	5.0E-7	=5.0E-7
%s	double	5.0E-7	=5.0E-7
%s	double	9.9999996	=9.9999996
%s	double	9.999999999999999E22	=9.999999999999999E22
%s	double	NaN	=NaN
%s	double	-Infinity	=-Infinity
%s	double	2.79988171063125E7	=2.79988171063125E7
%S	double	-0.0	=-0.0
%S	double	0.5	=0.5
%S	double	-1234567.891	=-1234567.891
%S	double	5.0E-7	=5.0E-7
%S	double	5.0E-7	=5.0E-7
%S	double	9.9999996	=9.9999996
%S	double	9.999999999999999E22	=9.999999999999999E22
%S	double	NaN	=NAN
%S	double	-Infinity	=-INFINITY
%S	double	2.79988171063125E7	=2.79988171063125E7
%10s|	double	-0.0	=      -0.0|
%10s|	double	0.5	=       0.5|
%10s|	double	-1234567.891	=-1234567.891|
%10s|	double	5.0E-7	=    5.0E-7|
%10s|	double	5.0E-7	=    5.0E-7|
%10s|	double	9.9999996	= 9.9999996|
%10s|	double	9.999999999999999E22	=9.999999999999999E22|
%10s|	double	NaN	=       NaN|
%10s|	double	-Infinity	= -Infinity|
%10s|	double	2.79988171063125E7	=2.79988171063125E7|
%-10s|	double	-0.0	=-0.0      |
%-10s|	double	0.5	=0.5       |
%-10s|	double	-1234567.891	=-1234567.891|
%-10s|	double	5.0E-7	=5.0E-7    |
%-10s|	double	5.0E-7	=5.0E-7    |
%-10s|	double	9.9999996	=9.9999996 |
%-10s|	double	9.999999999999999E22	=9.999999999999999E22|
%-10s|	double	NaN	=NaN       |
%-10s|	double	-Infinity	=-Infinity |
%-10s|	double	2.79988171063125E7	=2.79988171063125E7|
%.3s	double	-0.0	=-0.
%.3s	double	0.5	=0.5
%.3s	double	-1234567.891	=-12
%.3s	double	5.0E-7	=5.0
%.3s	double	5.0E-7	=5.0
%.3s	double	9.9999996	=9.9
%.3s	double	9.999999999999999E22	=9.9
%.3s	double	NaN	=NaN
%.3s	double	-Infinity	=-In
%.3s	double	2.79988171063125E7	=2.7
%b	double	-0.0	=true
%b	double	0.5	=true
%b	double	-1234567.891	=true
%b	double	5.0E-7	=true
%b	double	5.0E-7	=true
%b	double	9.9999996	=true
%b	double	9.999999999999999E22	=true
%b	double	NaN	=true
%b	double	-Infinity	=true
%b	double	2.79988171063125E7	=true
%B	double	-0.0	=TRUE
%B	double	0.5	=TRUE
%B	double	-1234567.891	=TRUE
%B	double	5.0E-7	=TRUE
%B	double	5.0E-7	=TRUE
%B	double	9.9999996	=TRUE
%B	double	9.999999999999999E22	=TRUE
%B	double	NaN	=TRUE
%B	double	-Infinity	=TRUE
%B	double	2.79988171063125E7	=TRUE
x=%6.6f%%%n	double	-0.0	=x=-0.000000%\n
x=%6.6f%%%n	double	0.5	=x=0.500000%\n
x=%6.6f%%%n	double	-1234567.891	=x=-1234567.891000%\n
x=%6.6f%%%n	double	5.0E-7	=x=0.000001%\n
x=%6.6f%%%n	double	5.0E-7	=x=0.000001%\n
x=%6.6f%%%n	double	9.9999996	=x=10.000000%\n
x=%6.6f%%%n	double	9.999999999999999E22	=x=99999999999999990000000.000000%\n
x=%6.6f%%%n	double	NaN	=x=   NaN%\n
x=%6.6f%%%n	double	-Infinity	=x=-Infinity%\n
x=%6.6f%%%n	double	2.79988171063125E7	=x=27998817.106313%\n
%1$s/%<.2f/%1$e	double	-0.0	=-0.0/-0.00/-0.000000e+00
%1$s/%<.2f/%1$e	double	0.5	=0.5/0.50/5.000000e-01
%1$s/%<.2f/%1$e	double	-1234567.891	=-1234567.891/-1234567.89/-1.234568e+06
%1$s/%<.2f/%1$e	double	5.0E-7	=5.0E-7/0.00/5.000000e-07
%1$s/%<.2f/%1$e	double	5.0E-7	=5.0E-7/0.00/5.000000e-07
%1$s/%<.2f/%1$e	double	9.9999996	=9.9999996/10.00/1.000000e+01
%1$s/%<.2f/%1$e	double	9.999999999999999E22	=9.999999999999999E22/99999999999999990000000.00/1.000000e+23
%1$s/%<.2f/%1$e	double	NaN	=NaN/NaN/NaN
%1$s/%<.2f/%1$e	double	-Infinity	=-Infinity/-Infinity/-Infinity
%1$s/%<.2f/%1$e	double	2.79988171063125E7	=2.79988171063125E7/27998817.11/2.799882e+07
%010f	double	-0.0	=-00.000000
%010f	double	0.5	=000.500000
%010f	double	-1234567.891	=-1234567.891000
%010f	double	5.0E-7	=000.000001
%010f	double	5.0E-7	=000.000001
%010f	double	9.9999996	=010.000000
%010f	double	9.999999999999999E22	=99999999999999990000000.000000
%010f	double	NaN	=       NaN
%010f	double	-Infinity	= -Infinity
%010f	double	2.79988171063125E7	=27998817.106313
%-10f|	double	-0.0	=-0.000000 |
%-10f|	double	0.5	=0.500000  |
%-10f|	double	-1234567.891	=-1234567.891000|
%-10f|	double	5.0E-7	=0.000001  |
%-10f|	double	5.0E-7	=0.000001  |
%-10f|	double	9.9999996	=10.000000 |
%-10f|	double	9.999999999999999E22	=99999999999999990000000.000000|
%-10f|	double	NaN	=NaN       |
%-10f|	double	-Infinity	=-Infinity |
%-10f|	double	2.79988171063125E7	=27998817.106313|
%d	long	5	=5
%d	long	-1234567	=-1234567
%d	long	1267484120000	=1267484120000
%5d	long	5	=    5
%5d	long	-1234567	=-1234567
%5d	long	1267484120000	=1267484120000
%-5d|	long	5	=5    |
%-5d|	long	-1234567	=-1234567|
%-5d|	long	1267484120000	=1267484120000|
%05d	long	5	=00005
%05d	long	-1234567	=-1234567
%05d	long	1267484120000	=1267484120000
%+d	long	5	=+5
%+d	long	-1234567	=-1234567
%+d	long	1267484120000	=+1267484120000
% d	long	5	= 5
% d	long	-1234567	=-1234567
% d	long	1267484120000	= 1267484120000
%,d	long	5	=5
%,d	long	-1234567	=-1,234,567
%,d	long	1267484120000	=1,267,484,120,000
%(d	long	5	=5
%(d	long	-1234567	=(1234567)
%(d	long	1267484120000	=1267484120000
%(08d	long	5	=00000005
%(08d	long	-1234567	=(1234567)
%(08d	long	1267484120000	=1267484120000
%s	long	5	=5
%s	long	-1234567	=-1234567
%s	long	1267484120000	=1267484120000
%tF	long	5	=1970-01-01
%tF	long	-1234567	=1969-12-31
%tF	long	1267484120000	=2010-03-01
%1$tFT%1$tH:%1$tM:%1$tS.%1$tL	long	5	=1970-01-01T00:00:00.005
%1$tFT%1$tH:%1$tM:%1$tS.%1$tL	long	-1234567	=1969-12-31T23:39:25.433
%1$tFT%1$tH:%1$tM:%1$tS.%1$tL	long	1267484120000	=2010-03-01T22:55:20.000
%f	long	5	!IllegalFormatConversionException
%f	long	-1234567	!IllegalFormatConversionException
%f	long	1267484120000	!IllegalFormatConversionException
%tc	long	5	=Thu Jan 01 00:00:00 UTC 1970
%tc	long	-1234567	=Wed Dec 31 23:39:25 UTC 1969
%tc	long	1267484120000	=Mon Mar 01 22:55:20 UTC 2010
%d	int	0	=0
%d	int	-42	=-42
%d	int	123456	=123456
%s	int	0	=0
%s	int	-42	=-42
%s	int	123456	=123456
%f	int	0	!IllegalFormatConversionException
%f	int	-42	!IllegalFormatConversionException
%f	int	123456	!IllegalFormatConversionException
%tF	int	0	!IllegalFormatConversionException
%tF	int	-42	!IllegalFormatConversionException
%tF	int	123456	!IllegalFormatConversionException
%08d	int	0	=00000000
%08d	int	-42	=-0000042
%08d	int	123456	=00123456
%s	boolean	true	=true
%s	boolean	false	=false
%b	boolean	true	=true
%b	boolean	false	=false
%B	boolean	true	=TRUE
%B	boolean	false	=FALSE
%5b|	boolean	true	= true|
%5b|	boolean	false	=false|
%.1b	boolean	true	=t
%.1b	boolean	false	=f
%d	boolean	true	!IllegalFormatConversionException
%d	boolean	false	!IllegalFormatConversionException
%f	boolean	true	!IllegalFormatConversionException
%f	boolean	false	!IllegalFormatConversionException
%s	String	Helium	=Helium
%s	String	null	=null
%S	String	Helium	=HELIUM
%S	String	null	=NULL
%8s|	String	Helium	=  Helium|
%8s|	String	null	=    null|
%-8s|	String	Helium	=Helium  |
%-8s|	String	null	=null    |
%.2s	String	Helium	=He
%.2s	String	null	=nu
%b	String	Helium	=true
%b	String	null	=false
%f	String	Helium	!IllegalFormatConversionException
%f	String	null	=null
%d	String	Helium	!IllegalFormatConversionException
%d	String	null	=null`;

function parseValue(type: string, text: string): JavaValue {
  if (type === 'String') return text === 'null' ? null : text;
  if (type === 'boolean') return text === 'true';
  return Number(text);
}

describe('javaFormat', () => {
  it.each(JAVA_CASES.split('\n').map((l) => l.split('\t') as [string, string, string, string]))('%s (%s %s) → %s', (format, type, value, expected) => {
    let got: string;
    try {
      got = '=' + javaFormat(format, parseValue(type, value), type as JavaType).replace(/\n/g, '\\n');
    } catch (e) {
      got = '!' + (e as JavaFormatError).javaException;
    }
    expect(got).toBe(expected);
  });

  it('formats the mission time', () => {
    const f = '%1$tFT%1$tH:%1$tM:%1$tS.%1$tL';
    expect(javaFormat(f, 1267484120000, 'long')).toBe('2010-03-01T22:55:20.000');
    expect(javaFormat(f, 0, 'long')).toBe('1970-01-01T00:00:00.000');
    expect(javaFormat('%1$tc|%1$tr|%1$tD|%1$tj|%1$te|%1$tB|%1$tA|%1$tN|%1$tk|%1$tl', -1, 'long')).toBe(
      'Wed Dec 31 23:59:59 UTC 1969|11:59:59 PM|12/31/69|365|31|December|Wednesday|999000000|23|11',
    );
    expect(javaFormat('%1$-30tF|%1$30TB|', -1, 'long')).toBe('1969-12-31                    |                      DECEMBER|');
  });

  it('rounds %f half-up from the Java digits, not from the binary value', () => {
    // JS toFixed gives the other result for most of these (the binary value is below the tie).
    const ties = `1.0000005	1.000001
0.0000005	0.000001
2.5	2.500000
0.125	0.125000
1.0E-7	0.000000
27998817.1063125	27998817.106313
600016.5656945	600016.565695
1234.5678905	1234.567891
0.0096000005	0.009600
-2.4993675	-2.499368
1.5E-6	0.000002
9.9999995	10.000000
99.9999995	100.000000
1767.0000005	1767.000001
1568.7794875	1568.779488
1898.1147615	1898.114762
1188.7353575	1188.735358
691.8933265	691.893327
238.4025065	238.402507
39.3744695	39.374470
1215.5210605	1215.521061
690.4560055	690.456006
1540.5735415	1540.573542
634.4097615	634.409762
1148.1703435	1148.170344
405.8888525	405.888853
1778.7037455	1778.703746
1389.9494885	1389.949489
1456.9744225	1456.974423
1785.2815185	1785.281519
1090.6777295	1090.677730
552.8344185	552.834419
1450.7263885	1450.726389
1909.8311675	1909.831168
831.5806835	831.580684
1938.4450035	1938.445004
1568.4788615	1568.478862
1800.4359845	1800.435985
47.6868845	47.686885
47.0686555	47.068656
1037.2953595	1037.295360
1312.9813685	1312.981369
219.7683395	219.768340
73.3815315	73.381532`.split('\n').map((l) => l.split('\t') as [string, string]);
    for (const [v, java] of ties) expect(javaFormat('%6.6f', Number(v), 'double'), v).toBe(java);
    expect(ties.filter(([v, java]) => Number(v).toFixed(6) !== java).length).toBeGreaterThan(30);
    expect(javaFormat('%.0f', 2.5, 'double')).toBe('3');
    expect(javaFormat('%.2f', 1.005, 'double')).toBe('1.01');
  });

  it('fast %f path equals half-up rounding of the Double.toString digits', () => {
    let seed = 12345;
    const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    for (let i = 0; i < 200000; i++) {
      const prec = i % 4 === 0 ? 6 : Math.floor(rnd() * 10);
      const scale = 10 ** (Math.floor(rnd() * 14) - 6);
      // every third value sits on a decimal tie at the rounding position
      const x = i % 3 === 0 ? ((Math.floor(rnd() * 1e9) + 0.5) / 10 ** prec) * (rnd() < 0.5 ? -1 : 1) : (rnd() - 0.5) * scale;
      const got = javaFixed(x, prec);
      const want = halfUpFromToString(x, prec);
      if (got !== want) expect(`${x} %.${prec}f → ${got}`).toBe(`${x} %.${prec}f → ${want}`);
    }
  });

  it('prints NaN and infinities padded, never zero-filled', () => {
    expect(javaFormat('%6.6f', NaN, 'double')).toBe('   NaN');
    expect(javaFormat('%10.3f', NaN, 'double')).toBe('       NaN');
    expect(javaFormat('%010f', -Infinity, 'double')).toBe(' -Infinity');
    expect(javaFormat('%+f', Infinity, 'double')).toBe('+Infinity');
  });

  it('rejects conversions that do not fit the type, naming format and type', () => {
    const cases: [string, JavaType, string][] = [
      ['%6.6f', 'long', 'f != java.lang.Long'],
      ['%d', 'double', 'd != java.lang.Double'],
      ['%tF', 'double', 'F != java.lang.Double'],
      ['x %E', 'int', 'e != java.lang.Integer'],
      ['%f', 'boolean', 'f != java.lang.Boolean'],
    ];
    for (const [format, type, msg] of cases) {
      expect(() => checkJavaFormat(format, type)).toThrow(msg);
      expect(() => checkJavaFormat(format, type)).toThrow(`format "${format}"`);
      expect(() => javaFormat(format, 1, type === 'boolean' ? 'boolean' : type)).toThrow(JavaFormatError);
    }
    // A null argument prints "null" whatever the conversion (Java does not look at its class).
    expect(javaFormat('%6.6f', null, 'String')).toBe('  null');
    expect(() => checkJavaFormat('%6.6f', 'String')).toThrow('f != java.lang.String');
  });

  it('rejects bad syntax at compile time', () => {
    for (const f of ['%', '%q', '%tq', '%2$s', '%s %s', '%-s', '%.2d', '%,e', '%--5s']) {
      expect(() => checkJavaFormat(f, 'double'), f).toThrow(JavaFormatError);
    }
    expect(() => compileJavaFormat('%x', 'int')).toThrow('not supported');
    for (const f of ['%s', '%6.6f', '%10.3e', '%-12.4f', 'a %% b %n', '%1$s %<s']) expect(() => checkJavaFormat(f, 'double')).not.toThrow();
  });
});

describe('formatDateTimeMs', () => {
  it('formats UTC milliseconds', () => {
    expect(formatDateTimeMs(0)).toBe('1970-01-01T00:00:00.000');
    expect(formatDateTimeMs(1267484120000)).toBe('2010-03-01T22:55:20.000');
    expect(formatDateTimeMs(1343481123421)).toBe('2012-07-28T13:12:03.421');
    expect(formatDateTimeMs(-1)).toBe('1969-12-31T23:59:59.999');
    expect(formatDateTimeMs(1267484100000 + 86400000 - 1)).toBe('2010-03-02T22:54:59.999');
  });
});

/** Independent reference: round the decimal text of Double.toString half-up with BigInt. */
function halfUpFromToString(x: number, prec: number): string {
  const t = javaDoubleToString(Math.abs(x));
  const [mant, e = '0'] = t.split('E');
  const [int, frac] = mant!.split('.') as [string, string];
  const digits = BigInt(int + frac);
  const shift = Number(e) - frac.length + prec; // value·10^prec = digits·10^shift
  let n: bigint;
  if (shift >= 0) n = digits * 10n ** BigInt(shift);
  else {
    const div = 10n ** BigInt(-shift);
    n = digits / div + (2n * (digits % div) >= div ? 1n : 0n);
  }
  const s = n.toString().padStart(prec + 1, '0');
  const sign = x < 0 || Object.is(x, -0) ? '-' : '';
  return sign + (prec > 0 ? s.slice(0, -prec) + '.' + s.slice(-prec) : s);
}
