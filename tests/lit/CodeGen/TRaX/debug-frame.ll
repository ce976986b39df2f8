; With debug information the prologue describes the frame for debuggers (.debug_frame): the
; CFA is the incoming sp, and ra and fp are saved at their slots below it. Without debug
; information no CFI is emitted (the code is the same either way).
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s
; RUN: sed -e '/^!llvm.module.flags/d' -e '/^!llvm.dbg.cu/d' -e 's/, !dbg ![0-9]*//g' %s \
; RUN:   | %llc -verify-machineinstrs | FileCheck %s --check-prefix=NODEBUG

declare i32 @leaf(i32)

define i32 @caller(i32 %x) nounwind !dbg !5 {
  %a = alloca [4 x i32], align 4
  %p = getelementptr [4 x i32], ptr %a, i32 0, i32 1
  store volatile i32 %x, ptr %p, align 4
  %r = call i32 @leaf(i32 %x), !dbg !8
  %s = add i32 %r, 1
  ret i32 %s, !dbg !8
}

; CHECK-LABEL: caller:
; CHECK: .cfi_sections .debug_frame
; CHECK-NEXT: .cfi_startproc
; CHECK: addi sp, sp, -[[SIZE:[0-9]+]]
; CHECK-NEXT: .cfi_def_cfa_offset [[SIZE]]
; CHECK-NEXT: sw ra, {{[0-9]+}}(sp)
; CHECK-NEXT: .cfi_offset ra, -4
; CHECK: jal ra, leaf
; CHECK: .cfi_endproc

; NODEBUG-LABEL: caller:
; NODEBUG-NOT: .cfi
; NODEBUG: jal ra, leaf
; NODEBUG-NOT: .cfi

!llvm.dbg.cu = !{!0}
!llvm.module.flags = !{!3, !4}
!0 = distinct !DICompileUnit(language: DW_LANG_C_plus_plus_14, file: !1, producer: "test", isOptimized: false, runtimeVersion: 0, emissionKind: FullDebug)
!1 = !DIFile(filename: "frame.cpp", directory: "/tmp")
!3 = !{i32 7, !"Dwarf Version", i32 5}
!4 = !{i32 2, !"Debug Info Version", i32 3}
!5 = distinct !DISubprogram(name: "caller", scope: !1, file: !1, line: 1, type: !6, scopeLine: 1, spFlags: DISPFlagDefinition, unit: !0)
!6 = !DISubroutineType(types: !7)
!7 = !{null}
!8 = !DILocation(line: 2, column: 3, scope: !5)
