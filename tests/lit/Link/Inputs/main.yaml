# trax_main: lui/addi of msg+2 (HI20/LO12), beq to _start (BRANCH), jalr ret; .data holds
# &trax_main (R_TRAX_32); .debug_info refers to trax_main and into .debug_str.
--- !ELF
FileHeader:
  Class:   ELFCLASS32
  Data:    ELFDATA2LSB
  Type:    ET_REL
  Machine: 0x5452
Sections:
  - Name:    .text
    Type:    SHT_PROGBITS
    Flags:   [ SHF_ALLOC, SHF_EXECINSTR ]
    AddressAlign: 4
    Content: "280100008201010060000000" 
  - Name:    .text.ret
    Type:    SHT_PROGBITS
    Flags:   [ SHF_ALLOC, SHF_EXECINSTR ]
    AddressAlign: 4
    Content: "18100000"
  - Name:    .rela.text
    Type:    SHT_RELA
    Link:    .symtab
    Info:    .text
    Relocations:
      - Offset: 0
        Symbol: msg
        Type:   2
      - Offset: 4
        Symbol: msg
        Type:   3
        Addend: 2
      - Offset: 8
        Symbol: _start
        Type:   4
  - Name:    .data
    Type:    SHT_PROGBITS
    Flags:   [ SHF_ALLOC, SHF_WRITE ]
    AddressAlign: 4
    Content: "0000000068690000"
  - Name:    .rela.data
    Type:    SHT_RELA
    Link:    .symtab
    Info:    .data
    Relocations:
      - Offset: 0
        Symbol: trax_main
        Type:   1
  - Name:    .bss
    Type:    SHT_NOBITS
    Flags:   [ SHF_ALLOC, SHF_WRITE ]
    AddressAlign: 16
    Size:    32
  - Name:    [[SLOTS=.trax.slots]]
    Type:    SHT_PROGBITS
    AddressAlign: 8
    Content: "0001000000000000"
  - Name:    .debug_str
    Type:    SHT_PROGBITS
    Flags:   [ SHF_MERGE, SHF_STRINGS ]
    Content: "6d61696e00"
  - Name:    .debug_info
    Type:    SHT_PROGBITS
    Content: "0000000000000000"
  - Name:    .rela.debug_info
    Type:    SHT_RELA
    Link:    .symtab
    Info:    .debug_info
    Relocations:
      - Offset: 0
        Symbol: trax_main
        Type:   1
      - Offset: 4
        Symbol: .debug_str
        Type:   1
        Addend: 4
Symbols:
  - Name:    .debug_str
    Type:    STT_SECTION
    Section: .debug_str
  - Name:    trax_main
    Section: .text
    Binding: STB_GLOBAL
    Type:    STT_FUNC
    Size:    12
  - Name:    msg
    Section: .data
    Value:   4
    Binding: STB_GLOBAL
    Type:    STT_OBJECT
  - Name:    buf
    Section: .bss
    Binding: STB_GLOBAL
    Type:    STT_OBJECT
    Size:    32
  - Name:    _start
    Binding: STB_GLOBAL
