; Values live through a register-starved inner loop are moved out of it before register
; allocation (TRaXSplitAroundLoops): 56 values loaded in the outer loop before the inner
; one and used only after it, against an inner loop of 12 loop-carried products. The
; pass spills them after their loads and reloads them after the inner loop, so nothing
; is spilled or reloaded inside it; a loop that fits is left alone; and the program
; computes the same sum with the pass as without it.
; REQUIRES: trax-backend, trax-llc, trax-as, trax-ld, trax-sim
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s
; RUN: %llc -O2 -trax-split-around-loops-trace -o /dev/null < %s 2>&1 \
; RUN:   | FileCheck %s --check-prefix=TRACE
; RUN: trax-llc -O2 -filetype=obj %s -o %t.o
; RUN: trax-llc -O2 -trax-split-around-loops=false -filetype=obj %s -o %t.off.o
; RUN: trax-as %S/../../E2E/Inputs/start.s -o %t.start.o
; RUN: trax-ld %t.start.o %t.o -o %t.exe
; RUN: trax-ld %t.start.o %t.off.o -o %t.off.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.exe | FileCheck %s --check-prefix=SUM
; RUN: trax-sim --tms 1 --tps 1 -q %t.off.exe | FileCheck %s --check-prefix=SUM

; The sum (gen: 3 outer iterations, 5 inner), and nothing else printed.
; SUM: 702246760
; SUM-NOT: {{.}}

; The outer loop, visited first, has nothing live through it; the inner loop lacks
; registers for some values, and exactly that many are moved out, each reloaded once
; after the inner loop (the latch, bb.3). @fits has the same loops with 20 values, which
; fit; trax_main has no loop.
; TRACE: split: loop %bb.1 depth 1 excess [[OUTER:[0-9]+]]: 0 of 0
; TRACE-NEXT: split: loop %bb.2 depth 2 excess [[N:[1-9][0-9]*]]: [[N]] of {{[0-9]+}}
; TRACE-NEXT: reloaded in %bb.3{{$}}
; TRACE-NOT: split:

; CHECK-LABEL: kernel:
; CHECK: Loop Header: Depth=1
; The values are stored once per outer iteration, before the inner loop...
; CHECK: Folded Spill
; CHECK: This Inner Loop Header: Depth=2
; ...and nothing touches the stack inside it.
; CHECK-NOT: (sp)
; CHECK: # %latch
; CHECK-NEXT: in Loop: Header=BB0_{{[0-9]+}} Depth=1
; CHECK-NEXT: Folded Reload
; CHECK-LABEL: fits:
; CHECK: Loop Header: Depth=1
; CHECK-NOT: (sp)
; CHECK: # %exit
; CHECK-LABEL: trax_main:

@data = internal global [256 x i32] [i32 12345, i32 -1640519190, i32 1013916571, i32 -626614964, i32 2027820797, i32 387289262, i32 -1253242273, i32 1401193488, i32 -239338047, i32 -1879869582, i32 774566179, i32 -865965356, i32 1788470405, i32 147938870, i32 -1492592665, i32 1161843096, i32 -478688439, i32 -2119219974, i32 535215787, i32 -1105315748, i32 1549120013, i32 -91411522, i32 -1731943057, i32 922492704, i32 -718038831, i32 1936396930, i32 295865395, i32 -1344666140, i32 1309769621, i32 -330761914, i32 -1971293449, i32 683142312, i32 -957389223, i32 1697046538, i32 56515003, i32 -1584016532, i32 1070419229, i32 -570112306, i32 2084323455, i32 443791920, i32 -1196739615, i32 1457696146, i32 -182835389, i32 -1823366924, i32 831068837, i32 -809462698, i32 1844973063, i32 204441528, i32 -1436090007, i32 1218345754, i32 -422185781, i32 -2062717316, i32 591718445, i32 -1048813090, i32 1605622671, i32 -34908864, i32 -1675440399, i32 978995362, i32 -661536173, i32 1992899588, i32 352368053, i32 -1288163482, i32 1366272279, i32 -274259256, i32 -1914790791, i32 739644970, i32 -900886565, i32 1753549196, i32 113017661, i32 -1527513874, i32 1126921887, i32 -513609648, i32 2140826113, i32 500294578, i32 -1140236957, i32 1514198804, i32 -126332731, i32 -1766864266, i32 887571495, i32 -752960040, i32 1901475721, i32 260944186, i32 -1379587349, i32 1274848412, i32 -365683123, i32 -2006214658, i32 648221103, i32 -992310432, i32 1662125329, i32 21593794, i32 -1618937741, i32 1035498020, i32 -605033515, i32 2049402246, i32 408870711, i32 -1231660824, i32 1422774937, i32 -217756598, i32 -1858288133, i32 796147628, i32 -844383907, i32 1810051854, i32 169520319, i32 -1471011216, i32 1183424545, i32 -457106990, i32 -2097638525, i32 556797236, i32 -1083734299, i32 1570701462, i32 -69830073, i32 -1710361608, i32 944074153, i32 -696457382, i32 1957978379, i32 317446844, i32 -1323084691, i32 1331351070, i32 -309180465, i32 -1949712000, i32 704723761, i32 -935807774, i32 1718627987, i32 78096452, i32 -1562435083, i32 1092000678, i32 -548530857, i32 2105904904, i32 465373369, i32 -1175158166, i32 1479277595, i32 -161253940, i32 -1801785475, i32 852650286, i32 -787881249, i32 1866554512, i32 226022977, i32 -1414508558, i32 1239927203, i32 -400604332, i32 -2041135867, i32 613299894, i32 -1027231641, i32 1627204120, i32 -13327415, i32 -1653858950, i32 1000576811, i32 -639954724, i32 2014481037, i32 373949502, i32 -1266582033, i32 1387853728, i32 -252677807, i32 -1893209342, i32 761226419, i32 -879305116, i32 1775130645, i32 134599110, i32 -1505932425, i32 1148503336, i32 -492028199, i32 -2132559734, i32 521876027, i32 -1118655508, i32 1535780253, i32 -104751282, i32 -1745282817, i32 909152944, i32 -731378591, i32 1923057170, i32 282525635, i32 -1358005900, i32 1296429861, i32 -344101674, i32 -1984633209, i32 669802552, i32 -970728983, i32 1683706778, i32 43175243, i32 -1597356292, i32 1057079469, i32 -583452066, i32 2070983695, i32 430452160, i32 -1210079375, i32 1444356386, i32 -196175149, i32 -1836706684, i32 817729077, i32 -822802458, i32 1831633303, i32 191101768, i32 -1449429767, i32 1205005994, i32 -435525541, i32 -2076057076, i32 578378685, i32 -1062152850, i32 1592282911, i32 -48248624, i32 -1688780159, i32 965655602, i32 -674875933, i32 1979559828, i32 339028293, i32 -1301503242, i32 1352932519, i32 -287599016, i32 -1928130551, i32 726305210, i32 -914226325, i32 1740209436, i32 99677901, i32 -1540853634, i32 1113582127, i32 -526949408, i32 2127486353, i32 486954818, i32 -1153576717, i32 1500859044, i32 -139672491, i32 -1780204026, i32 874231735, i32 -766299800, i32 1888135961, i32 247604426, i32 -1392927109, i32 1261508652, i32 -379022883, i32 -2019554418, i32 634881343, i32 -1005650192, i32 1648785569, i32 8254034, i32 -1632277501, i32 1022158260, i32 -618373275, i32 2036062486, i32 395530951, i32 -1245000584, i32 1409435177, i32 -231096358, i32 -1871627893, i32 782807868, i32 -857723667, i32 1796712094, i32 156180559, i32 -1484350976, i32 1170084785, i32 -470446750, i32 -2110978285, i32 543457476, i32 -1097074059, i32 1557361702, i32 -83169833, i32 -1723701368]

define i32 @kernel(i32 %n, i32 %m) {
entry:
  br label %outer

outer:
  %j = phi i32 [ 0, %entry ], [ %j.next, %latch ]
  %sum = phi i32 [ 0, %entry ], [ %sum.next, %latch ]
  %j7 = mul i32 %j, 7
  %ai0 = add i32 %j7, 0
  %am0 = and i32 %ai0, 255
  %ap0 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am0
  %a0 = load volatile i32, ptr %ap0
  %ai1 = add i32 %j7, 3
  %am1 = and i32 %ai1, 255
  %ap1 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am1
  %a1 = load volatile i32, ptr %ap1
  %ai2 = add i32 %j7, 6
  %am2 = and i32 %ai2, 255
  %ap2 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am2
  %a2 = load volatile i32, ptr %ap2
  %ai3 = add i32 %j7, 9
  %am3 = and i32 %ai3, 255
  %ap3 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am3
  %a3 = load volatile i32, ptr %ap3
  %ai4 = add i32 %j7, 12
  %am4 = and i32 %ai4, 255
  %ap4 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am4
  %a4 = load volatile i32, ptr %ap4
  %ai5 = add i32 %j7, 15
  %am5 = and i32 %ai5, 255
  %ap5 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am5
  %a5 = load volatile i32, ptr %ap5
  %ai6 = add i32 %j7, 18
  %am6 = and i32 %ai6, 255
  %ap6 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am6
  %a6 = load volatile i32, ptr %ap6
  %ai7 = add i32 %j7, 21
  %am7 = and i32 %ai7, 255
  %ap7 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am7
  %a7 = load volatile i32, ptr %ap7
  %ai8 = add i32 %j7, 24
  %am8 = and i32 %ai8, 255
  %ap8 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am8
  %a8 = load volatile i32, ptr %ap8
  %ai9 = add i32 %j7, 27
  %am9 = and i32 %ai9, 255
  %ap9 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am9
  %a9 = load volatile i32, ptr %ap9
  %ai10 = add i32 %j7, 30
  %am10 = and i32 %ai10, 255
  %ap10 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am10
  %a10 = load volatile i32, ptr %ap10
  %ai11 = add i32 %j7, 33
  %am11 = and i32 %ai11, 255
  %ap11 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am11
  %a11 = load volatile i32, ptr %ap11
  %ai12 = add i32 %j7, 36
  %am12 = and i32 %ai12, 255
  %ap12 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am12
  %a12 = load volatile i32, ptr %ap12
  %ai13 = add i32 %j7, 39
  %am13 = and i32 %ai13, 255
  %ap13 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am13
  %a13 = load volatile i32, ptr %ap13
  %ai14 = add i32 %j7, 42
  %am14 = and i32 %ai14, 255
  %ap14 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am14
  %a14 = load volatile i32, ptr %ap14
  %ai15 = add i32 %j7, 45
  %am15 = and i32 %ai15, 255
  %ap15 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am15
  %a15 = load volatile i32, ptr %ap15
  %ai16 = add i32 %j7, 48
  %am16 = and i32 %ai16, 255
  %ap16 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am16
  %a16 = load volatile i32, ptr %ap16
  %ai17 = add i32 %j7, 51
  %am17 = and i32 %ai17, 255
  %ap17 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am17
  %a17 = load volatile i32, ptr %ap17
  %ai18 = add i32 %j7, 54
  %am18 = and i32 %ai18, 255
  %ap18 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am18
  %a18 = load volatile i32, ptr %ap18
  %ai19 = add i32 %j7, 57
  %am19 = and i32 %ai19, 255
  %ap19 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am19
  %a19 = load volatile i32, ptr %ap19
  %ai20 = add i32 %j7, 60
  %am20 = and i32 %ai20, 255
  %ap20 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am20
  %a20 = load volatile i32, ptr %ap20
  %ai21 = add i32 %j7, 63
  %am21 = and i32 %ai21, 255
  %ap21 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am21
  %a21 = load volatile i32, ptr %ap21
  %ai22 = add i32 %j7, 66
  %am22 = and i32 %ai22, 255
  %ap22 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am22
  %a22 = load volatile i32, ptr %ap22
  %ai23 = add i32 %j7, 69
  %am23 = and i32 %ai23, 255
  %ap23 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am23
  %a23 = load volatile i32, ptr %ap23
  %ai24 = add i32 %j7, 72
  %am24 = and i32 %ai24, 255
  %ap24 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am24
  %a24 = load volatile i32, ptr %ap24
  %ai25 = add i32 %j7, 75
  %am25 = and i32 %ai25, 255
  %ap25 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am25
  %a25 = load volatile i32, ptr %ap25
  %ai26 = add i32 %j7, 78
  %am26 = and i32 %ai26, 255
  %ap26 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am26
  %a26 = load volatile i32, ptr %ap26
  %ai27 = add i32 %j7, 81
  %am27 = and i32 %ai27, 255
  %ap27 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am27
  %a27 = load volatile i32, ptr %ap27
  %ai28 = add i32 %j7, 84
  %am28 = and i32 %ai28, 255
  %ap28 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am28
  %a28 = load volatile i32, ptr %ap28
  %ai29 = add i32 %j7, 87
  %am29 = and i32 %ai29, 255
  %ap29 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am29
  %a29 = load volatile i32, ptr %ap29
  %ai30 = add i32 %j7, 90
  %am30 = and i32 %ai30, 255
  %ap30 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am30
  %a30 = load volatile i32, ptr %ap30
  %ai31 = add i32 %j7, 93
  %am31 = and i32 %ai31, 255
  %ap31 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am31
  %a31 = load volatile i32, ptr %ap31
  %ai32 = add i32 %j7, 96
  %am32 = and i32 %ai32, 255
  %ap32 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am32
  %a32 = load volatile i32, ptr %ap32
  %ai33 = add i32 %j7, 99
  %am33 = and i32 %ai33, 255
  %ap33 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am33
  %a33 = load volatile i32, ptr %ap33
  %ai34 = add i32 %j7, 102
  %am34 = and i32 %ai34, 255
  %ap34 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am34
  %a34 = load volatile i32, ptr %ap34
  %ai35 = add i32 %j7, 105
  %am35 = and i32 %ai35, 255
  %ap35 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am35
  %a35 = load volatile i32, ptr %ap35
  %ai36 = add i32 %j7, 108
  %am36 = and i32 %ai36, 255
  %ap36 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am36
  %a36 = load volatile i32, ptr %ap36
  %ai37 = add i32 %j7, 111
  %am37 = and i32 %ai37, 255
  %ap37 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am37
  %a37 = load volatile i32, ptr %ap37
  %ai38 = add i32 %j7, 114
  %am38 = and i32 %ai38, 255
  %ap38 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am38
  %a38 = load volatile i32, ptr %ap38
  %ai39 = add i32 %j7, 117
  %am39 = and i32 %ai39, 255
  %ap39 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am39
  %a39 = load volatile i32, ptr %ap39
  %ai40 = add i32 %j7, 120
  %am40 = and i32 %ai40, 255
  %ap40 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am40
  %a40 = load volatile i32, ptr %ap40
  %ai41 = add i32 %j7, 123
  %am41 = and i32 %ai41, 255
  %ap41 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am41
  %a41 = load volatile i32, ptr %ap41
  %ai42 = add i32 %j7, 126
  %am42 = and i32 %ai42, 255
  %ap42 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am42
  %a42 = load volatile i32, ptr %ap42
  %ai43 = add i32 %j7, 129
  %am43 = and i32 %ai43, 255
  %ap43 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am43
  %a43 = load volatile i32, ptr %ap43
  %ai44 = add i32 %j7, 132
  %am44 = and i32 %ai44, 255
  %ap44 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am44
  %a44 = load volatile i32, ptr %ap44
  %ai45 = add i32 %j7, 135
  %am45 = and i32 %ai45, 255
  %ap45 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am45
  %a45 = load volatile i32, ptr %ap45
  %ai46 = add i32 %j7, 138
  %am46 = and i32 %ai46, 255
  %ap46 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am46
  %a46 = load volatile i32, ptr %ap46
  %ai47 = add i32 %j7, 141
  %am47 = and i32 %ai47, 255
  %ap47 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am47
  %a47 = load volatile i32, ptr %ap47
  %ai48 = add i32 %j7, 144
  %am48 = and i32 %ai48, 255
  %ap48 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am48
  %a48 = load volatile i32, ptr %ap48
  %ai49 = add i32 %j7, 147
  %am49 = and i32 %ai49, 255
  %ap49 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am49
  %a49 = load volatile i32, ptr %ap49
  %ai50 = add i32 %j7, 150
  %am50 = and i32 %ai50, 255
  %ap50 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am50
  %a50 = load volatile i32, ptr %ap50
  %ai51 = add i32 %j7, 153
  %am51 = and i32 %ai51, 255
  %ap51 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am51
  %a51 = load volatile i32, ptr %ap51
  %ai52 = add i32 %j7, 156
  %am52 = and i32 %ai52, 255
  %ap52 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am52
  %a52 = load volatile i32, ptr %ap52
  %ai53 = add i32 %j7, 159
  %am53 = and i32 %ai53, 255
  %ap53 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am53
  %a53 = load volatile i32, ptr %ap53
  %ai54 = add i32 %j7, 162
  %am54 = and i32 %ai54, 255
  %ap54 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am54
  %a54 = load volatile i32, ptr %ap54
  %ai55 = add i32 %j7, 165
  %am55 = and i32 %ai55, 255
  %ap55 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am55
  %a55 = load volatile i32, ptr %ap55
  br label %inner

inner:
  %t = phi i32 [ 0, %outer ], [ %t.next, %inner ]
  %c0 = phi i32 [ 1, %outer ], [ %cn0, %inner ]
  %c1 = phi i32 [ 2, %outer ], [ %cn1, %inner ]
  %c2 = phi i32 [ 3, %outer ], [ %cn2, %inner ]
  %c3 = phi i32 [ 4, %outer ], [ %cn3, %inner ]
  %c4 = phi i32 [ 5, %outer ], [ %cn4, %inner ]
  %c5 = phi i32 [ 6, %outer ], [ %cn5, %inner ]
  %c6 = phi i32 [ 7, %outer ], [ %cn6, %inner ]
  %c7 = phi i32 [ 8, %outer ], [ %cn7, %inner ]
  %c8 = phi i32 [ 9, %outer ], [ %cn8, %inner ]
  %c9 = phi i32 [ 10, %outer ], [ %cn9, %inner ]
  %c10 = phi i32 [ 11, %outer ], [ %cn10, %inner ]
  %c11 = phi i32 [ 12, %outer ], [ %cn11, %inner ]
  %t5 = mul i32 %t, 5
  %xi = add i32 %t5, %j
  %xm = and i32 %xi, 255
  %xp = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %xm
  %x = load i32, ptr %xp
  %cm0 = mul i32 %c0, %c1
  %cn0 = add i32 %cm0, %x
  %cm1 = mul i32 %c1, %c2
  %cn1 = add i32 %cm1, %x
  %cm2 = mul i32 %c2, %c3
  %cn2 = add i32 %cm2, %x
  %cm3 = mul i32 %c3, %c4
  %cn3 = add i32 %cm3, %x
  %cm4 = mul i32 %c4, %c5
  %cn4 = add i32 %cm4, %x
  %cm5 = mul i32 %c5, %c6
  %cn5 = add i32 %cm5, %x
  %cm6 = mul i32 %c6, %c7
  %cn6 = add i32 %cm6, %x
  %cm7 = mul i32 %c7, %c8
  %cn7 = add i32 %cm7, %x
  %cm8 = mul i32 %c8, %c9
  %cn8 = add i32 %cm8, %x
  %cm9 = mul i32 %c9, %c10
  %cn9 = add i32 %cm9, %x
  %cm10 = mul i32 %c10, %c11
  %cn10 = add i32 %cm10, %x
  %cm11 = mul i32 %c11, %c0
  %cn11 = add i32 %cm11, %x
  %t.next = add i32 %t, 1
  %more = icmp slt i32 %t.next, %m
  br i1 %more, label %inner, label %latch

latch:
  %p0 = mul i32 %a0, %cn0
  %s0 = add i32 0, %p0
  %p1 = mul i32 %a1, %cn1
  %s1 = add i32 %s0, %p1
  %p2 = mul i32 %a2, %cn2
  %s2 = add i32 %s1, %p2
  %p3 = mul i32 %a3, %cn3
  %s3 = add i32 %s2, %p3
  %p4 = mul i32 %a4, %cn4
  %s4 = add i32 %s3, %p4
  %p5 = mul i32 %a5, %cn5
  %s5 = add i32 %s4, %p5
  %p6 = mul i32 %a6, %cn6
  %s6 = add i32 %s5, %p6
  %p7 = mul i32 %a7, %cn7
  %s7 = add i32 %s6, %p7
  %p8 = mul i32 %a8, %cn8
  %s8 = add i32 %s7, %p8
  %p9 = mul i32 %a9, %cn9
  %s9 = add i32 %s8, %p9
  %p10 = mul i32 %a10, %cn10
  %s10 = add i32 %s9, %p10
  %p11 = mul i32 %a11, %cn11
  %s11 = add i32 %s10, %p11
  %p12 = mul i32 %a12, %cn0
  %s12 = add i32 %s11, %p12
  %p13 = mul i32 %a13, %cn1
  %s13 = add i32 %s12, %p13
  %p14 = mul i32 %a14, %cn2
  %s14 = add i32 %s13, %p14
  %p15 = mul i32 %a15, %cn3
  %s15 = add i32 %s14, %p15
  %p16 = mul i32 %a16, %cn4
  %s16 = add i32 %s15, %p16
  %p17 = mul i32 %a17, %cn5
  %s17 = add i32 %s16, %p17
  %p18 = mul i32 %a18, %cn6
  %s18 = add i32 %s17, %p18
  %p19 = mul i32 %a19, %cn7
  %s19 = add i32 %s18, %p19
  %p20 = mul i32 %a20, %cn8
  %s20 = add i32 %s19, %p20
  %p21 = mul i32 %a21, %cn9
  %s21 = add i32 %s20, %p21
  %p22 = mul i32 %a22, %cn10
  %s22 = add i32 %s21, %p22
  %p23 = mul i32 %a23, %cn11
  %s23 = add i32 %s22, %p23
  %p24 = mul i32 %a24, %cn0
  %s24 = add i32 %s23, %p24
  %p25 = mul i32 %a25, %cn1
  %s25 = add i32 %s24, %p25
  %p26 = mul i32 %a26, %cn2
  %s26 = add i32 %s25, %p26
  %p27 = mul i32 %a27, %cn3
  %s27 = add i32 %s26, %p27
  %p28 = mul i32 %a28, %cn4
  %s28 = add i32 %s27, %p28
  %p29 = mul i32 %a29, %cn5
  %s29 = add i32 %s28, %p29
  %p30 = mul i32 %a30, %cn6
  %s30 = add i32 %s29, %p30
  %p31 = mul i32 %a31, %cn7
  %s31 = add i32 %s30, %p31
  %p32 = mul i32 %a32, %cn8
  %s32 = add i32 %s31, %p32
  %p33 = mul i32 %a33, %cn9
  %s33 = add i32 %s32, %p33
  %p34 = mul i32 %a34, %cn10
  %s34 = add i32 %s33, %p34
  %p35 = mul i32 %a35, %cn11
  %s35 = add i32 %s34, %p35
  %p36 = mul i32 %a36, %cn0
  %s36 = add i32 %s35, %p36
  %p37 = mul i32 %a37, %cn1
  %s37 = add i32 %s36, %p37
  %p38 = mul i32 %a38, %cn2
  %s38 = add i32 %s37, %p38
  %p39 = mul i32 %a39, %cn3
  %s39 = add i32 %s38, %p39
  %p40 = mul i32 %a40, %cn4
  %s40 = add i32 %s39, %p40
  %p41 = mul i32 %a41, %cn5
  %s41 = add i32 %s40, %p41
  %p42 = mul i32 %a42, %cn6
  %s42 = add i32 %s41, %p42
  %p43 = mul i32 %a43, %cn7
  %s43 = add i32 %s42, %p43
  %p44 = mul i32 %a44, %cn8
  %s44 = add i32 %s43, %p44
  %p45 = mul i32 %a45, %cn9
  %s45 = add i32 %s44, %p45
  %p46 = mul i32 %a46, %cn10
  %s46 = add i32 %s45, %p46
  %p47 = mul i32 %a47, %cn11
  %s47 = add i32 %s46, %p47
  %p48 = mul i32 %a48, %cn0
  %s48 = add i32 %s47, %p48
  %p49 = mul i32 %a49, %cn1
  %s49 = add i32 %s48, %p49
  %p50 = mul i32 %a50, %cn2
  %s50 = add i32 %s49, %p50
  %p51 = mul i32 %a51, %cn3
  %s51 = add i32 %s50, %p51
  %p52 = mul i32 %a52, %cn4
  %s52 = add i32 %s51, %p52
  %p53 = mul i32 %a53, %cn5
  %s53 = add i32 %s52, %p53
  %p54 = mul i32 %a54, %cn6
  %s54 = add i32 %s53, %p54
  %p55 = mul i32 %a55, %cn7
  %s55 = add i32 %s54, %p55
  %sum.next = add i32 %sum, %s55
  %j.next = add i32 %j, 1
  %again = icmp slt i32 %j.next, %n
  br i1 %again, label %outer, label %exit

exit:
  ret i32 %sum.next
}

; The same shape with 20 values: it fits, so nothing moves (no trace line).
define i32 @fits(i32 %n, i32 %m) {
entry:
  br label %outer

outer:
  %j = phi i32 [ 0, %entry ], [ %j.next, %latch ]
  %sum = phi i32 [ 0, %entry ], [ %sum.next, %latch ]
  %j7 = mul i32 %j, 7
  %ai0 = add i32 %j7, 0
  %am0 = and i32 %ai0, 255
  %ap0 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am0
  %a0 = load volatile i32, ptr %ap0
  %ai1 = add i32 %j7, 3
  %am1 = and i32 %ai1, 255
  %ap1 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am1
  %a1 = load volatile i32, ptr %ap1
  %ai2 = add i32 %j7, 6
  %am2 = and i32 %ai2, 255
  %ap2 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am2
  %a2 = load volatile i32, ptr %ap2
  %ai3 = add i32 %j7, 9
  %am3 = and i32 %ai3, 255
  %ap3 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am3
  %a3 = load volatile i32, ptr %ap3
  %ai4 = add i32 %j7, 12
  %am4 = and i32 %ai4, 255
  %ap4 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am4
  %a4 = load volatile i32, ptr %ap4
  %ai5 = add i32 %j7, 15
  %am5 = and i32 %ai5, 255
  %ap5 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am5
  %a5 = load volatile i32, ptr %ap5
  %ai6 = add i32 %j7, 18
  %am6 = and i32 %ai6, 255
  %ap6 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am6
  %a6 = load volatile i32, ptr %ap6
  %ai7 = add i32 %j7, 21
  %am7 = and i32 %ai7, 255
  %ap7 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am7
  %a7 = load volatile i32, ptr %ap7
  %ai8 = add i32 %j7, 24
  %am8 = and i32 %ai8, 255
  %ap8 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am8
  %a8 = load volatile i32, ptr %ap8
  %ai9 = add i32 %j7, 27
  %am9 = and i32 %ai9, 255
  %ap9 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am9
  %a9 = load volatile i32, ptr %ap9
  %ai10 = add i32 %j7, 30
  %am10 = and i32 %ai10, 255
  %ap10 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am10
  %a10 = load volatile i32, ptr %ap10
  %ai11 = add i32 %j7, 33
  %am11 = and i32 %ai11, 255
  %ap11 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am11
  %a11 = load volatile i32, ptr %ap11
  %ai12 = add i32 %j7, 36
  %am12 = and i32 %ai12, 255
  %ap12 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am12
  %a12 = load volatile i32, ptr %ap12
  %ai13 = add i32 %j7, 39
  %am13 = and i32 %ai13, 255
  %ap13 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am13
  %a13 = load volatile i32, ptr %ap13
  %ai14 = add i32 %j7, 42
  %am14 = and i32 %ai14, 255
  %ap14 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am14
  %a14 = load volatile i32, ptr %ap14
  %ai15 = add i32 %j7, 45
  %am15 = and i32 %ai15, 255
  %ap15 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am15
  %a15 = load volatile i32, ptr %ap15
  %ai16 = add i32 %j7, 48
  %am16 = and i32 %ai16, 255
  %ap16 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am16
  %a16 = load volatile i32, ptr %ap16
  %ai17 = add i32 %j7, 51
  %am17 = and i32 %ai17, 255
  %ap17 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am17
  %a17 = load volatile i32, ptr %ap17
  %ai18 = add i32 %j7, 54
  %am18 = and i32 %ai18, 255
  %ap18 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am18
  %a18 = load volatile i32, ptr %ap18
  %ai19 = add i32 %j7, 57
  %am19 = and i32 %ai19, 255
  %ap19 = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %am19
  %a19 = load volatile i32, ptr %ap19
  br label %inner

inner:
  %t = phi i32 [ 0, %outer ], [ %t.next, %inner ]
  %c0 = phi i32 [ 1, %outer ], [ %cn0, %inner ]
  %c1 = phi i32 [ 2, %outer ], [ %cn1, %inner ]
  %c2 = phi i32 [ 3, %outer ], [ %cn2, %inner ]
  %c3 = phi i32 [ 4, %outer ], [ %cn3, %inner ]
  %c4 = phi i32 [ 5, %outer ], [ %cn4, %inner ]
  %c5 = phi i32 [ 6, %outer ], [ %cn5, %inner ]
  %c6 = phi i32 [ 7, %outer ], [ %cn6, %inner ]
  %c7 = phi i32 [ 8, %outer ], [ %cn7, %inner ]
  %c8 = phi i32 [ 9, %outer ], [ %cn8, %inner ]
  %c9 = phi i32 [ 10, %outer ], [ %cn9, %inner ]
  %c10 = phi i32 [ 11, %outer ], [ %cn10, %inner ]
  %c11 = phi i32 [ 12, %outer ], [ %cn11, %inner ]
  %t5 = mul i32 %t, 5
  %xi = add i32 %t5, %j
  %xm = and i32 %xi, 255
  %xp = getelementptr inbounds [256 x i32], ptr @data, i32 0, i32 %xm
  %x = load i32, ptr %xp
  %cm0 = mul i32 %c0, %c1
  %cn0 = add i32 %cm0, %x
  %cm1 = mul i32 %c1, %c2
  %cn1 = add i32 %cm1, %x
  %cm2 = mul i32 %c2, %c3
  %cn2 = add i32 %cm2, %x
  %cm3 = mul i32 %c3, %c4
  %cn3 = add i32 %cm3, %x
  %cm4 = mul i32 %c4, %c5
  %cn4 = add i32 %cm4, %x
  %cm5 = mul i32 %c5, %c6
  %cn5 = add i32 %cm5, %x
  %cm6 = mul i32 %c6, %c7
  %cn6 = add i32 %cm6, %x
  %cm7 = mul i32 %c7, %c8
  %cn7 = add i32 %cm7, %x
  %cm8 = mul i32 %c8, %c9
  %cn8 = add i32 %cm8, %x
  %cm9 = mul i32 %c9, %c10
  %cn9 = add i32 %cm9, %x
  %cm10 = mul i32 %c10, %c11
  %cn10 = add i32 %cm10, %x
  %cm11 = mul i32 %c11, %c0
  %cn11 = add i32 %cm11, %x
  %t.next = add i32 %t, 1
  %more = icmp slt i32 %t.next, %m
  br i1 %more, label %inner, label %latch

latch:
  %p0 = mul i32 %a0, %cn0
  %s0 = add i32 0, %p0
  %p1 = mul i32 %a1, %cn1
  %s1 = add i32 %s0, %p1
  %p2 = mul i32 %a2, %cn2
  %s2 = add i32 %s1, %p2
  %p3 = mul i32 %a3, %cn3
  %s3 = add i32 %s2, %p3
  %p4 = mul i32 %a4, %cn4
  %s4 = add i32 %s3, %p4
  %p5 = mul i32 %a5, %cn5
  %s5 = add i32 %s4, %p5
  %p6 = mul i32 %a6, %cn6
  %s6 = add i32 %s5, %p6
  %p7 = mul i32 %a7, %cn7
  %s7 = add i32 %s6, %p7
  %p8 = mul i32 %a8, %cn8
  %s8 = add i32 %s7, %p8
  %p9 = mul i32 %a9, %cn9
  %s9 = add i32 %s8, %p9
  %p10 = mul i32 %a10, %cn10
  %s10 = add i32 %s9, %p10
  %p11 = mul i32 %a11, %cn11
  %s11 = add i32 %s10, %p11
  %p12 = mul i32 %a12, %cn0
  %s12 = add i32 %s11, %p12
  %p13 = mul i32 %a13, %cn1
  %s13 = add i32 %s12, %p13
  %p14 = mul i32 %a14, %cn2
  %s14 = add i32 %s13, %p14
  %p15 = mul i32 %a15, %cn3
  %s15 = add i32 %s14, %p15
  %p16 = mul i32 %a16, %cn4
  %s16 = add i32 %s15, %p16
  %p17 = mul i32 %a17, %cn5
  %s17 = add i32 %s16, %p17
  %p18 = mul i32 %a18, %cn6
  %s18 = add i32 %s17, %p18
  %p19 = mul i32 %a19, %cn7
  %s19 = add i32 %s18, %p19
  %sum.next = add i32 %sum, %s19
  %j.next = add i32 %j, 1
  %again = icmp slt i32 %j.next, %n
  br i1 %again, label %outer, label %exit

exit:
  ret i32 %sum.next
}

declare void @__trax_printi(i32)

define void @trax_main() {
  %s = call i32 @kernel(i32 3, i32 5)
  call void @__trax_printi(i32 %s)
  ret void
}
