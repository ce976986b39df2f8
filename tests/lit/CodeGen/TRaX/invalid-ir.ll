; IR that parses but is not valid (the verifier's "does not dominate all uses") is an error
; naming the file, exit 1, not a crash in the code generator; so is a file that is neither
; IR text nor bitcode. An empty module is valid and gives an empty object.
; REQUIRES: trax-llc
; RUN: split-file %s %t
; RUN: not trax-llc %t/dominance.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=VERIFY
; VERIFY: Instruction does not dominate all uses!
; VERIFY: trax-llc: error: {{.*}}dominance.ll: the IR is not valid (see above)
; RUN: printf '\001\002\003garbage' > %t/junk.bc
; RUN: not trax-llc %t/junk.bc -o /dev/null 2>&1 | FileCheck %s --check-prefix=JUNK
; JUNK: trax-llc: {{.*}}junk.bc:1:1: error: expected top-level entity
; RUN: trax-llc -filetype=obj %t/empty.ll -o %t/empty.o

;--- dominance.ll
define void @g() {
  %u = add i32 %v, 1
  %v = add i32 %u, 1
  ret void
}
;--- empty.ll
