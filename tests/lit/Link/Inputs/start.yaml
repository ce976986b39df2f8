# _start: jal ra, trax_main; halt. Reads slots 0 and 1 (the test sets e_flags bit 0, fma).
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
    Content: "6900000001000058"
  - Name:    .rela.text
    Type:    SHT_RELA
    Link:    .symtab
    Info:    .text
    Relocations:
      - Offset: 0
        Symbol: trax_main
        Type:   5
  - Name:    .trax.slots
    Type:    SHT_PROGBITS
    AddressAlign: 8
    Content: "0300000000000000"
Symbols:
  - Name:    _start
    Section: .text
    Binding: STB_GLOBAL
    Type:    STT_FUNC
  - Name:    trax_main
    Binding: STB_GLOBAL
  - Name:    counter
    Index:   SHN_COMMON
    Value:   4
    Size:    4
    Binding: STB_GLOBAL
    Type:    STT_OBJECT
