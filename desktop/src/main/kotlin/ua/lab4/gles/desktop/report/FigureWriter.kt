package ua.lab4.gles.desktop.report

import java.awt.image.BufferedImage
import java.io.File

/**
 * How every subsection of section 3 writes: its heading and lead paragraph ([subsection]), a picture copied into
 * [figures] and sized to fit 16 × 12 cm ([place]), the picture with «Рисунок N – …» below it ([figure]), and a table's
 * caption «Таблиця N – …» numbered through [numbers] ([tableCaption]). [uk] and [language] are the report's language.
 */
class FigureWriter(
    val doc: ReportDocument,
    val texts: ReportTexts,
    val numbers: ReportNumbers,
    val language: ReportLanguage,
    private val figures: File
) {
    val uk = language == ReportLanguage.UK

    /** [source] (a PNG or JPEG) as figures/[name].png. */
    fun place(source: File, name: String): FigureImage = FigureImage.place(source, figures, name, MAX_W, MAX_H)

    /** [image] as figures/[name].png. */
    fun place(image: BufferedImage, name: String): FigureImage = FigureImage.place(image, figures, name, MAX_W, MAX_H)

    /** A level-2 heading, then [lead], the paragraph kept on the figure's page. */
    fun subsection(title: String, lead: String) {
        doc.heading(2, title)
        doc.paragraph("FigureLead", lead.trim())
    }

    /** [picture] and its caption «Рисунок [n] – [caption]» below it. */
    fun figure(picture: FigureImage, n: Int, caption: String) {
        doc.pictures(listOf(picture))
        doc.plain("ImageCaption", "${texts.figure} $n – $caption")
    }

    /** «Таблиця N – [title]», N the next table's number. */
    fun tableCaption(title: String) = "${texts.table} ${numbers.nextTable()} – $title"

    private companion object {
        const val MAX_W = PageGeometry.MAX_FIGURE_WIDTH_CM
        const val MAX_H = PageGeometry.MAX_FIGURE_HEIGHT_CM
    }
}
