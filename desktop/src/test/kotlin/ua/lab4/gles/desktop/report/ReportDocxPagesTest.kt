package ua.lab4.gles.desktop.report

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl
import ua.lab4.gles.desktop.report.WrittenReport.Companion.attr

/**
 * The pages of the written report's DOCX ([WrittenReport]): A4 and the ДСТУ 3008 margins in both sections, the
 * page-number field, the title page in its own section without a header, holding the title fields and no figure.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportDocxPagesTest {
    private val report get() = WrittenReport.get()

    @Test
    fun `A4 with the margins of ДСТУ 3008 in every section`() {
        val sections = report.sections
        assertEquals(2, sections.size, "the title page's section and the body's")
        for (s in sections) {
            assertEquals(11906, attr(s, "w:pgSz", "w:w"), s)
            assertEquals(16838, attr(s, "w:pgSz", "w:h"), s)
            assertEquals(1701, attr(s, "w:pgMar", "w:left"), "left 30 mm")
            assertTrue(attr(s, "w:pgMar", "w:right")!! in 567..850, "right 10-15 mm")
            assertEquals(1134, attr(s, "w:pgMar", "w:top"), "top 20 mm")
            assertEquals(1134, attr(s, "w:pgMar", "w:bottom"), "bottom 20 mm")
        }
        assertTrue(sections[0].contains("<w:titlePg/>"), "the title page's section: a first page of its own")
    }

    @Test
    fun `page numbers from page 2, the title page alone in its own section without a header`() {
        val docx = report.docx
        val document = report.document
        assertTrue(
            docx.headers.any { it.contains("w:instr=\"PAGE\"") || it.contains(">PAGE<") },
            "a PAGE field in a header"
        )
        val (title, body) = report.sections
        assertFalse(title.contains("headerReference"), "the title page's section has no header: no number")
        assertTrue(body.contains("headerReference"), "the body's section has the numbered header")
        val titleText = docx.texts(document.substringBefore(title))
        assertTrue(titleText.contains("МІНІСТЕРСТВО ОСВІТИ І НАУКИ УКРАЇНИ") && titleText.contains("ЗВІТ"), titleText)
        assertTrue(
            titleText.contains("Олена Коваленко") && titleText.contains("КП-21") && titleText.contains("Мельник")
        )
        assertTrue(titleText.contains(TitleFields.BLANK), "missing fields are lines to fill in")
        assertFalse(titleText.contains("Варіант завдання") || titleText.contains("null"), titleText)
        assertFalse(document.substringBefore(title).contains("<w:drawing>"))
    }
}
