; Bad input gets a located error and a non-zero exit, never a crash.
; REQUIRES: trax-backend, trax-llc
; RUN: split-file %s %t
; RUN: not trax-llc %t/syntax.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=SYNTAX
; RUN: not trax-llc %t/triple.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=TRIPLE
; RUN: not trax-llc %t/unsupported.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=UNSUP
; RUN: not %llc %t/unsupported.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=UNSUP
; RUN: printf 'BC\xc0\xde\x35\x14' > %t/truncated.bc
; RUN: not trax-llc %t/truncated.bc -o /dev/null 2>&1 | FileCheck %s --check-prefix=BITCODE
; RUN: not trax-llc -O7 %t/triple.ll 2>&1 | FileCheck %s --check-prefix=OPT

; SYNTAX: syntax.ll:2:3: error: expected type
; TRIPLE: error: {{.*}}triple.ll: target triple 'x86_64-pc-linux-gnu' is not TRaX
; UNSUP-DAG: error: scene.c:12:7: in function narrow {{.*}}: global memory (address space 1) is accessed in 32-bit words only
; UNSUP-DAG: error: {{.*}}in function reserved {{.*}}: '__trax_frobnicate' is reserved for TRaX operations
; UNSUP-DAG: error: {{.*}}in function xchg {{.*}}: global registers support atomicrmw add, sub and uinc_wrap
; UNSUP-DAG: error: {{.*}}in function local_atomic {{.*}}: the local store is private to a thread
; UNSUP-DAG: error: {{.*}}in function wrong_arity {{.*}}: '__trax_printi' is reserved
; UNSUP-DAG: error: {{.*}}in function deep {{.*}}: only depth 0 of llvm.frameaddress
; BITCODE: truncated.bc: error:
; OPT: error: invalid optimization level -O7

;--- syntax.ll
define i32 @f( {
  ret i32 0
}
;--- triple.ll
target triple = "x86_64-pc-linux-gnu"
define void @f() { ret void }
;--- unsupported.ll
define i32 @narrow(ptr addrspace(1) %p) {
  %v = load i8, ptr addrspace(1) %p, !dbg !8
  %r = zext i8 %v to i32
  ret i32 %r
}
declare void @__trax_frobnicate()
define void @reserved() {
  call void @__trax_frobnicate()
  ret void
}
define i32 @xchg(ptr addrspace(2) %p) {
  %v = atomicrmw xchg ptr addrspace(2) %p, i32 3 seq_cst
  ret i32 %v
}
define i32 @local_atomic(ptr %p) {
  %v = atomicrmw add ptr %p, i32 1 seq_cst
  ret i32 %v
}
declare void @__trax_printi(i32, i32)
define void @wrong_arity() {
  call void @__trax_printi(i32 1, i32 2)
  ret void
}
define ptr @deep() {
  %f = call ptr @llvm.frameaddress.p0(i32 1)
  ret ptr %f
}
declare ptr @llvm.frameaddress.p0(i32)
!llvm.dbg.cu = !{!0}
!llvm.module.flags = !{!3}
!0 = distinct !DICompileUnit(language: DW_LANG_C99, file: !1, emissionKind: FullDebug)
!1 = !DIFile(filename: "scene.c", directory: "/src")
!3 = !{i32 2, !"Debug Info Version", i32 3}
!5 = distinct !DISubprogram(name: "narrow", scope: !1, file: !1, line: 10, type: !6, unit: !0, spFlags: DISPFlagDefinition)
!6 = !DISubroutineType(types: !7)
!7 = !{}
!8 = !DILocation(line: 12, column: 7, scope: !5)
