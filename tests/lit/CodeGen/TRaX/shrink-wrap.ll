; Shrink-wrapping: a function whose early exit needs no frame saves ra and moves sp only
; on the path that calls (rv32imf's 64-bit division helpers do the same on their fast
; path). Not with debug information, whose call-frame information describes one
; prologue at entry: the same function with a DISubprogram keeps its frame at entry.
; The recursion, calls and frames of E2E/abi.ll run on trax-sim with shrink-wrapping.
; REQUIRES: trax-backend
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s

declare i32 @work(i32)

define i32 @early_exit(i32 %n) {
; CHECK-LABEL: early_exit:
; CHECK-NEXT: .Lfunc_begin0:
; CHECK: # %bb.0:
; CHECK-NEXT: beq a0, zero, .LBB0_2
; CHECK-NEXT: # %bb.1: # %call
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, work
; CHECK-NEXT: addi a0, a0, 1
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB0_2: # %done
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jalr zero, ra, 0
  %z = icmp eq i32 %n, 0
  br i1 %z, label %done, label %call
call:
  %r = call i32 @work(i32 %n)
  %s = add i32 %r, 1
  ret i32 %s
done:
  ret i32 0
}

define i32 @early_exit_dbg(i32 %n) !dbg !5 {
; CHECK-LABEL: early_exit_dbg:
; CHECK-NEXT: .Lfunc_begin1:
; CHECK: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK: .Ltmp0:
; CHECK: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK: beq a0, zero, .LBB1_2
; CHECK-NEXT: # %bb.1: # %call
; CHECK-NEXT: jal ra, work
; CHECK-NEXT: addi a0, a0, 1
; CHECK-NEXT: jal zero, .LBB1_3
; CHECK-NEXT: .LBB1_2: # %done
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: .LBB1_3: # %done
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .Ltmp1:
  %z = icmp eq i32 %n, 0, !dbg !8
  br i1 %z, label %done, label %call, !dbg !8
call:
  %r = call i32 @work(i32 %n), !dbg !8
  %s = add i32 %r, 1, !dbg !8
  ret i32 %s, !dbg !8
done:
  ret i32 0, !dbg !8
}

!llvm.dbg.cu = !{!0}
!llvm.module.flags = !{!3, !4}
!0 = distinct !DICompileUnit(language: DW_LANG_C99, file: !1, producer: "test", isOptimized: true, runtimeVersion: 0, emissionKind: FullDebug)
!1 = !DIFile(filename: "shrink-wrap.c", directory: "/")
!3 = !{i32 2, !"Debug Info Version", i32 3}
!4 = !{i32 7, !"Dwarf Version", i32 5}
!5 = distinct !DISubprogram(name: "early_exit_dbg", scope: !1, file: !1, line: 1, type: !6, scopeLine: 1, spFlags: DISPFlagDefinition | DISPFlagOptimized, unit: !0)
!6 = !DISubroutineType(types: !7)
!7 = !{null}
!8 = !DILocation(line: 2, column: 1, scope: !5)
