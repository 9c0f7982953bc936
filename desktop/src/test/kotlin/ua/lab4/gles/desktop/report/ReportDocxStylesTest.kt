package ua.lab4.gles.desktop.report

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl
import ua.lab4.gles.desktop.report.WrittenReport.Companion.attr

/**
 * The styles of the written report's DOCX ([WrittenReport]), read by id: Times New Roman 14 pt at 1.5 with the
 * 1.25 cm indent, listings Courier New 10 pt single, bold headings, centred figure captions; and every style the
 * body uses is one the document defines.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportDocxStylesTest {
    private val report get() = WrittenReport.get()
    private val styles get() = report.docx.styles

    private fun style(id: String): String =
        Regex("<w:style\\b[^>]*w:styleId=\"$id\".*?</w:style>", RegexOption.DOT_MATCHES_ALL).find(styles)?.value
            ?: error("no style $id")

    @Test
    fun `Times New Roman 14 pt at 1,5 spacing, listings Courier New 10 pt single`() {
        val normal = style("Normal")
        assertTrue(normal.contains("w:ascii=\"Times New Roman\""), normal)
        assertEquals(28, attr(normal, "w:sz", "w:val"))
        assertEquals(360, attr(normal, "w:spacing", "w:line"))
        assertEquals(709, attr(normal, "w:ind", "w:firstLine"), "first-line indent 1.25 cm")
        val code = style("SourceCode")
        assertTrue(code.contains("w:ascii=\"Courier New\""), code)
        assertEquals(20, attr(code, "w:sz", "w:val"))
        assertEquals(240, attr(code, "w:spacing", "w:line"))
        for (id in listOf("Heading1", "Heading2")) {
            assertTrue(Regex("<w:b\\s*/>").containsMatchIn(style(id)), "$id bold")
        }
        assertTrue(style("ImageCaption").contains("w:val=\"center\""), "figure captions centred")
    }

    @Test
    fun `every paragraph, run and table is in a style the document defines`() {
        val defined = Regex("w:styleId=\"([^\"]+)\"").findAll(styles).map { it.groupValues[1] }.toSet()
        val used = Regex("<w:(?:pStyle|rStyle|tblStyle) w:val=\"([^\"]+)\"").findAll(report.document)
            .map { it.groupValues[1] }.toSet()
        assertTrue(
            used.containsAll(listOf("Heading1", "Heading2", "SourceCode", "ImageCaption", "TableCaption")),
            "$used"
        )
        assertEquals(emptySet<String>(), used - defined, "styles used but not defined")
    }
}
