//===-- TRaXRegisterInfo.td - TRaX registers ---------------*- tablegen -*-===//
//
// 64 general-purpose registers; one file holds integers and floats (docs/isa.md).
// The primary name is the number (r5); the alternative name is the software name (a1).
//
//===----------------------------------------------------------------------===//

let Namespace = "TRaX" in {
def ABIRegAltName : RegAltNameIndex;

class TRaXReg<bits<16> Enc, string n, list<string> alt> : Register<n, alt> {
  let HWEncoding = Enc;
  let RegAltNameIndices = [ABIRegAltName];
}
}

def R0 : TRaXReg<0, "r0", ["zero"]>, DwarfRegNum<[0]>;
def R1 : TRaXReg<1, "r1", ["ra"]>, DwarfRegNum<[1]>;
def R2 : TRaXReg<2, "r2", ["sp"]>, DwarfRegNum<[2]>;
def R3 : TRaXReg<3, "r3", ["fp"]>, DwarfRegNum<[3]>;
def R4 : TRaXReg<4, "r4", ["a0"]>, DwarfRegNum<[4]>;
def R5 : TRaXReg<5, "r5", ["a1"]>, DwarfRegNum<[5]>;
def R6 : TRaXReg<6, "r6", ["a2"]>, DwarfRegNum<[6]>;
def R7 : TRaXReg<7, "r7", ["a3"]>, DwarfRegNum<[7]>;
def R8 : TRaXReg<8, "r8", ["a4"]>, DwarfRegNum<[8]>;
def R9 : TRaXReg<9, "r9", ["a5"]>, DwarfRegNum<[9]>;
def R10 : TRaXReg<10, "r10", ["a6"]>, DwarfRegNum<[10]>;
def R11 : TRaXReg<11, "r11", ["a7"]>, DwarfRegNum<[11]>;
def R12 : TRaXReg<12, "r12", ["t0"]>, DwarfRegNum<[12]>;
def R13 : TRaXReg<13, "r13", ["t1"]>, DwarfRegNum<[13]>;
def R14 : TRaXReg<14, "r14", ["t2"]>, DwarfRegNum<[14]>;
def R15 : TRaXReg<15, "r15", ["t3"]>, DwarfRegNum<[15]>;
def R16 : TRaXReg<16, "r16", ["t4"]>, DwarfRegNum<[16]>;
def R17 : TRaXReg<17, "r17", ["t5"]>, DwarfRegNum<[17]>;
def R18 : TRaXReg<18, "r18", ["t6"]>, DwarfRegNum<[18]>;
def R19 : TRaXReg<19, "r19", ["t7"]>, DwarfRegNum<[19]>;
def R20 : TRaXReg<20, "r20", ["t8"]>, DwarfRegNum<[20]>;
def R21 : TRaXReg<21, "r21", ["t9"]>, DwarfRegNum<[21]>;
def R22 : TRaXReg<22, "r22", ["t10"]>, DwarfRegNum<[22]>;
def R23 : TRaXReg<23, "r23", ["t11"]>, DwarfRegNum<[23]>;
def R24 : TRaXReg<24, "r24", ["t12"]>, DwarfRegNum<[24]>;
def R25 : TRaXReg<25, "r25", ["t13"]>, DwarfRegNum<[25]>;
def R26 : TRaXReg<26, "r26", ["t14"]>, DwarfRegNum<[26]>;
def R27 : TRaXReg<27, "r27", ["t15"]>, DwarfRegNum<[27]>;
def R28 : TRaXReg<28, "r28", ["t16"]>, DwarfRegNum<[28]>;
def R29 : TRaXReg<29, "r29", ["t17"]>, DwarfRegNum<[29]>;
def R30 : TRaXReg<30, "r30", ["t18"]>, DwarfRegNum<[30]>;
def R31 : TRaXReg<31, "r31", ["t19"]>, DwarfRegNum<[31]>;
def R32 : TRaXReg<32, "r32", ["t20"]>, DwarfRegNum<[32]>;
def R33 : TRaXReg<33, "r33", ["t21"]>, DwarfRegNum<[33]>;
def R34 : TRaXReg<34, "r34", ["t22"]>, DwarfRegNum<[34]>;
def R35 : TRaXReg<35, "r35", ["t23"]>, DwarfRegNum<[35]>;
def R36 : TRaXReg<36, "r36", ["s0"]>, DwarfRegNum<[36]>;
def R37 : TRaXReg<37, "r37", ["s1"]>, DwarfRegNum<[37]>;
def R38 : TRaXReg<38, "r38", ["s2"]>, DwarfRegNum<[38]>;
def R39 : TRaXReg<39, "r39", ["s3"]>, DwarfRegNum<[39]>;
def R40 : TRaXReg<40, "r40", ["s4"]>, DwarfRegNum<[40]>;
def R41 : TRaXReg<41, "r41", ["s5"]>, DwarfRegNum<[41]>;
def R42 : TRaXReg<42, "r42", ["s6"]>, DwarfRegNum<[42]>;
def R43 : TRaXReg<43, "r43", ["s7"]>, DwarfRegNum<[43]>;
def R44 : TRaXReg<44, "r44", ["s8"]>, DwarfRegNum<[44]>;
def R45 : TRaXReg<45, "r45", ["s9"]>, DwarfRegNum<[45]>;
def R46 : TRaXReg<46, "r46", ["s10"]>, DwarfRegNum<[46]>;
def R47 : TRaXReg<47, "r47", ["s11"]>, DwarfRegNum<[47]>;
def R48 : TRaXReg<48, "r48", ["s12"]>, DwarfRegNum<[48]>;
def R49 : TRaXReg<49, "r49", ["s13"]>, DwarfRegNum<[49]>;
def R50 : TRaXReg<50, "r50", ["s14"]>, DwarfRegNum<[50]>;
def R51 : TRaXReg<51, "r51", ["s15"]>, DwarfRegNum<[51]>;
def R52 : TRaXReg<52, "r52", ["s16"]>, DwarfRegNum<[52]>;
def R53 : TRaXReg<53, "r53", ["s17"]>, DwarfRegNum<[53]>;
def R54 : TRaXReg<54, "r54", ["s18"]>, DwarfRegNum<[54]>;
def R55 : TRaXReg<55, "r55", ["s19"]>, DwarfRegNum<[55]>;
def R56 : TRaXReg<56, "r56", ["s20"]>, DwarfRegNum<[56]>;
def R57 : TRaXReg<57, "r57", ["s21"]>, DwarfRegNum<[57]>;
def R58 : TRaXReg<58, "r58", ["s22"]>, DwarfRegNum<[58]>;
def R59 : TRaXReg<59, "r59", ["s23"]>, DwarfRegNum<[59]>;
def R60 : TRaXReg<60, "r60", ["s24"]>, DwarfRegNum<[60]>;
def R61 : TRaXReg<61, "r61", ["s25"]>, DwarfRegNum<[61]>;
def R62 : TRaXReg<62, "r62", ["s26"]>, DwarfRegNum<[62]>;
def R63 : TRaXReg<63, "r63", ["s27"]>, DwarfRegNum<[63]>;

// Allocation order: temporaries first (free to clobber), then arguments, then the
// callee-saved registers (each costs a spill in the prologue), fp last. zero, ra and sp
// are not allocatable (ra is saved like a callee-saved register when a call clobbers it).
def GPR : RegisterClass<"TRaX", [i32, f32], 32,
    (add (sequence "R%u", 12, 35), (sequence "R%u", 4, 11),
         (sequence "R%u", 36, 63), R3, R0, R1, R2)>;
