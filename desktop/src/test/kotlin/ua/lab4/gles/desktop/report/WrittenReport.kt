package ua.lab4.gles.desktop.report

import java.io.File
import java.nio.file.Files

/**
 * The report as the teacher gets it, written once per test JVM from the project as cloned (no pandoc: Apache POI
 * over the reference document) for the `ReportDocx*Test` classes and [ReportPdfTest], with the PDF where
 * LibreOffice is installed (`./lab4 test` installs it; under Maven `lab4.requireTools=true` asks for it). Each
 * class that reads it runs only with headless GL ([ua.lab4.gles.desktop.NeedsHeadlessGl]): the figures render.
 */
internal class WrittenReport private constructor(val out: File, val pdf: File?) {
    val file = File(out, "report.docx")
    val docx = DocxParts(file)
    val document get() = docx.document

    /** The document's sections (w:sectPr), in order: the title page's, then the body's. */
    val sections: List<String> by lazy {
        Regex("<w:sectPr\\b.*?</w:sectPr>", RegexOption.DOT_MATCHES_ALL).findAll(document).map { it.value }.toList()
    }

    companion object {
        val root: File = File("..").canonicalFile

        private val written: Result<WrittenReport> by lazy { runCatching { write() } }

        /** The report, written on the first call; a failure to write fails every test that asks, with its cause. */
        fun get(): WrittenReport = written.getOrThrow()

        private fun write(): WrittenReport {
            val out = Files.createTempDirectory("report").toFile()
            val request = ReportRequest(
                TitleFields(name = "Олена Коваленко", group = "КП-21", teacher = "доц. Мельник В. П.", variant = "7"),
                out = out,
                root = root,
                pdf = PdfConverter.soffice() != null || System.getProperty("lab4.requireTools") == "true"
            )
            val files = Report.write(request)
            return WrittenReport(out, files.firstOrNull { it.extension == "pdf" })
        }

        /** The integer attribute [name] of the first [element] in [xml], or null. */
        fun attr(xml: String, element: String, name: String): Int? =
            Regex("<$element\\b[^>]*\\b$name=\"(\\d+)\"").find(xml)?.groupValues?.get(1)?.toInt()
    }
}
