package ua.lab4.gles.desktop.report

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl

/**
 * The formulas of the written report's DOCX ([WrittenReport]): five display equations (m:oMathPara), the general
 * one and each mode's with its own coefficients in Ukrainian notation, numbered (1)-(5); inline equations (m:oMath)
 * in the text; no TeX left as text.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportDocxFormulasTest {
    @Test
    fun `formulas are Word equations with each mode's own numbers, no TeX left as text`() {
        val report = WrittenReport.get()
        val docx = report.docx
        val document = report.document
        val equations = docx.blocks.filter { it.contains("<m:oMathPara>") }
        assertEquals(5, equations.size, "the general formula and one per mode")
        // An equation's text as its runs read, with each growing pair of parentheses (m:d) written back as ( ).
        val texts = equations.map { eq ->
            val parenthesised = eq.replace("</m:dPr><m:e>", "</m:dPr><m:e><m:t>(</m:t>")
                .replace("</m:e></m:d>", "<m:t>)</m:t></m:e></m:d>")
            docx.texts(parenthesised).replace("\u2003", " ")
        }
        assertTrue(texts[0].contains("Cres=F(D)⋅(KaCaCp+KdcosθCCp+KscospαC)"), texts[0])
        assertTrue(equations[0].contains("<m:f>"), "F(D) as a fraction")
        // The modes' defaults as the engine sets them (Lighting.kt), in Ukrainian notation, numbered (2)-(5).
        assertTrue(texts[1].startsWith("Cres=F(D)⋅(0,30CaCp+0,70cosθCCp)") && texts[1].contains("1+1,00D2"), texts[1])
        assertTrue(texts[2].startsWith("Cres=0,30CaCp+0,70cos200αC") && !texts[2].contains("F(D)"), texts[2])
        assertTrue(texts[3].contains("0,30CaCp+0,40cosθCCp+0,30cos200αC") && texts[3].contains("C=2,0⋅(1; 1; 1)"))
        assertTrue(texts[4].contains("1+0,10D2") && texts[4].contains("Ca=C"), texts[4])
        texts.forEachIndexed { i, t -> assertTrue(t.trimEnd().endsWith("(${i + 1})"), t) }
        val inline = Regex("<m:oMath>").findAll(document).count() - equations.size
        assertTrue(inline >= 15, "the symbols after «де» and the answers' formulas are equations too: $inline")
        val plainText = Regex("<w:t(?:\\s[^>]*)?>([^<]*)</w:t>").findAll(document).map { it.groupValues[1] }
            .filter { it.contains("\\cos") || it.contains("\\theta") || it.contains("_{") || it.contains('§') }.toList()
        assertEquals(emptyList<String>(), plainText, "TeX printed as text")
    }
}
